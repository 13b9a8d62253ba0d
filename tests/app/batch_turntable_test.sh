#!/usr/bin/env bash
# Batches (several scenes into -o FOLDER/) and turntables (--turntable N into numbered frames),
# end to end: outputs, names, one line per failed file, exit codes, same bits as single renders.
# Usage: batch_turntable_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
source "$(dirname "$0")/cli_helpers.sh" "$@"

a=$src/tests/data/gltf/fan.gltf
b=$src/tests/data/gltf/strip.gltf
bad=$src/tests/data/gltf/bad/invalid_json.gltf
small=(--res 24x16 --spp 2)

# A batch renders each scene to FOLDER/STEM.png; a broken file is one line and the rest render.
mkdir out
expect 1 "^batch: 2 of 3 scenes rendered to out/, 1 failed$" -- render "$a" "$bad" "$b" -o out/ "${small[@]}" -q
has "^glint: error: .*invalid_json.gltf: "
[ "$(grep -c "^glint: error: " <<<"$out")" -eq 1 ] && pass || fail "not one error line: $out"
[ -f out/fan.png ] && [ -f out/strip.png ] && [ ! -e out/invalid_json.png ] && pass ||
  fail "batch outputs: $(ls out)"
# Same bits as rendering each file alone.
expect 0 "" -- render "$a" -o fan.png "${small[@]}" -q
cmp -s fan.png out/fan.png && pass || fail "a batch's image differs from the single render's"
expect 0 "files done" -- render "$a" "$b" -o out/ "${small[@]}" --format exr
[ -f out/fan.exr ] && [ -f out/strip.exr ] && pass || fail "--format exr: $(ls out)"
# One existing folder without a trailing slash is a batch too.
rm -rf one && mkdir one
expect 0 "" -- render "$a" -o one "${small[@]}" -q
[ -f one/fan.png ] && pass || fail "-o one (a folder): $(ls one)"
# Usage errors: nothing is rendered.
expect 2 "would both write" -- render "$a" "$src/tests/data/gltf/bad/../fan.gltf" -o out/ -q
expect 2 "folder does not exist: missing/" -- render "$a" "$b" -o missing/ -q
expect 2 "--format: only for a batch" -- render "$a" -o x.png --format exr
[ -e x.png ] || [ -e missing ] && fail "a usage error wrote something" || pass

# A turntable writes N frames into the run of #, each from its own side of the model.
expect 0 "spin_03.png: 24x16" -- render "$b" -o spin_##.png "${small[@]}" --turntable 4
[ -f spin_00.png ] && [ -f spin_01.png ] && [ -f spin_02.png ] && [ -f spin_03.png ] &&
  [ ! -e spin_04.png ] && pass || fail "turntable frames: $(ls spin_*)"
cmp -s spin_00.png spin_01.png && fail "two turntable frames are the same image" || pass
# Without a run of #, _### goes before the extension; frames say which they are.
expect 0 "" -- render "$b" -o turn.exr "${small[@]}" --turntable 3 -q
[ -f turn_000.exr ] && [ -f turn_002.exr ] && [ ! -e turn.exr ] && pass || fail "turn_###: $(ls turn*)"
iinfo -v turn_002.exr | grep -q 'glint:turntable_frame: "2"' && pass ||
  fail "no glint:turntable_frame in turn_002.exr"
# Each frame records its own view: the orbit moves the camera, the lens stays the automatic 40 deg.
view() { iinfo -v "$1" | grep "glint:camera_$2: "; }
[ "$(view turn_000.exr to_world)" != "$(view turn_002.exr to_world)" ] && pass ||
  fail "turntable frames record the same camera: $(view turn_000.exr to_world)"
view turn_002.exr projection | grep -q '"perspective yfov 0.69813168"' && pass ||
  fail "turn_002.exr's projection: $(view turn_002.exr projection)"
# The same frames with 1 and 2 threads.
expect 0 "" -- render "$b" -o t1_#.exr "${small[@]}" --turntable 2 --threads 1 -q
expect 0 "" -- render "$b" -o t2_#.exr "${small[@]}" --turntable 2 --threads 2 -q
idiff -a t1_1.exr t2_1.exr >/dev/null 2>&1 && pass || fail "turntable frames differ by thread count"

finish
