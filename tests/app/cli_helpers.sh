# Shared by the command-line test scripts; source it with the script's arguments:
#   source cli_helpers.sh GLINT SOURCE_DIR WORK_DIR
# It sets $glint and $src, empties WORK_DIR and enters it, and defines pass, fail, expect, has,
# hasnt and finish.
glint=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1

passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }

# expect CODE PATTERN -- ARGS...: exit code and a stderr/stdout line matching PATTERN. The
# output stays in $out for has and hasnt.
expect() {
  local code=$1 pattern=$2
  shift 3
  out=$("$glint" "$@" 2>&1)
  local rc=$?
  if [ "$rc" -ne "$code" ]; then
    fail "glint $* exited $rc, expected $code; output: $out"
  elif ! grep -qE -- "$pattern" <<<"$out"; then
    fail "glint $* printed no line matching '$pattern'; output: $out"
  else
    pass
  fi
}

# has PATTERN / hasnt PATTERN: the last expect's output has (has not) a line matching PATTERN.
has() { grep -qE -- "$1" <<<"$out" && pass || fail "no line matching '$1' in: $out"; }
hasnt() { grep -qE -- "$1" <<<"$out" && fail "unexpected line matching '$1' in: $out" || pass; }

# The closing line and exit status of a test script.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
