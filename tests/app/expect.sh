# Shared by the command-line test scripts (source it after setting $glint): counters, and
# `expect CODE PATTERN -- ARGS...`, which runs glint and checks its exit code and output.
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }

# expect CODE PATTERN -- ARGS...: exit code and a stderr/stdout line matching PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 3
  local out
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

# The closing line and exit status of a test script.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
