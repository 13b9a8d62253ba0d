#!/usr/bin/env bash
# End-to-end checks of the glint command line: exit codes (0 ok, 1 bad input, 2 bad usage),
# one-line errors that name the file, and outputs that are never created or clobbered on error.
# Usage: cli_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
glint=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1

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

scene=$src/scenes/cornell_box.gltf
data=$src/tests/data/gltf

expect 0 '^glint 0\.1\.0$' -- --version
expect 0 'render' -- --help
expect 2 'subcommand is required' --
expect 2 'required' -- render "$scene"
expect 2 'unknown|extra|not expected' -- render "$scene" -o a.png --frobnicate
expect 2 'spp' -- render "$scene" -o a.png --spp 0
expect 2 'res' -- render "$scene" -o a.png --res 0x10
expect 2 'res' -- render "$scene" -o a.png --res big
expect 2 'threads' -- render "$scene" -o a.png --threads -3
expect 2 "cannot write images of type '.xyz'" -- render "$scene" -o a.xyz
expect 2 'folder does not exist' -- render "$scene" -o missing/a.png
expect 1 "^glint: error: .*nope.gltf: no such file$" -- render nope.gltf -o a.png
expect 1 "bad_json.gltf: " -- render "$data/bad_json.gltf" -o a.png
expect 1 "bad_index.gltf: accessor [0-9]+: index 3 exceeds vertex count 3" -- render "$data/bad_index.gltf" -o a.png
expect 1 "no camera named 'nope'" -- render "$scene" -o a.png --camera nope
expect 1 "camera 7 does not exist" -- render "$scene" -o a.png --camera 7
[ -e a.png ] && fail "a failed render left a.png behind" || pass

# A failed render never touches an existing output.
echo previous > keep.png
expect 1 'no such file' -- render nope.gltf -o keep.png
[ "$(cat keep.png)" = previous ] && pass || fail "keep.png was clobbered"

# A good render: the stats line, a PNG of the asked size, no temporary files left.
expect 0 'ok.png: 40x30, 2 spp, 36 triangles, .* Mrays/s' -- render "$scene" -o ok.png --res 40x30 --spp 2
iinfo ok.png 2>/dev/null | grep -q '40 x   30, 3 channel, uint8 png' && pass || fail "ok.png: $(iinfo ok.png 2>&1)"
[ "$(ls -A | grep -c tmp)" -eq 0 ] && pass || fail "temporary files left: $(ls -A)"

# EXR output carries the AOV channels.
expect 0 'ok.exr' -- render "$scene" -o ok.exr --res 40x30 --spp 1
iinfo -v ok.exr 2>/dev/null | grep -q 'channel list: R, G, B, A, Z, N.X, N.Y, N.Z, albedo.R, albedo.G, albedo.B' && pass ||
  fail "ok.exr channels: $(iinfo -v ok.exr 2>&1 | grep -i channel)"

# Same bits whatever the thread count.
"$glint" render "$src/scenes/default.gltf" -o t1.exr --res 64x36 --spp 3 --threads 1 -q &&
  "$glint" render "$src/scenes/default.gltf" -o t2.exr --res 64x36 --spp 3 --threads 2 -q &&
  idiff -a t1.exr t2.exr >/dev/null 2>&1 && pass || fail "renders with 1 and 2 threads differ"

# glint info lists what was loaded, including what was skipped.
expect 0 'triangles +36' -- info "$scene"
expect 0 'cameras +3' -- info "$src/scenes/multi_camera.gltf"
expect 0 'mode (POINTS|LINES) skipped' -- info "$data/points_lines.gltf"
expect 1 'no such file' -- info nope.gltf

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
