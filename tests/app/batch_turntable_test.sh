#!/usr/bin/env bash
# Batches (several scenes into -o FOLDER/), turntables (--turntable N into numbered frames) and
# animation sequences (--frames F0-F1 --fps N, the same), end to end: outputs, names, one line per failed file, exit codes, same bits as single renders.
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

# Animation sequences (scenes/animated.gltf: a skin, a morph, STEP and LINEAR tracks, a moving
# light): each frame is the same file, byte for byte, as --anim-time F / fps renders alone, with
# any thread count and either BVH update; -o's run of # gives the zero-padded frame number.
anim=$src/scenes/animated.gltf
seq=(--res 40x30 --spp 2)
# Frames 10 to 12 move the column and the ball, and frame 12 (0.5 s) the box too: 7 placements of
# the 4 instances in 3 re-poses.
expect 0 "^sequence: 4 frames, BVH built once and refitted 3 times, 2.3 of 4 mesh instances placed again per frame$" -- render "$anim" -o walk_####.exr "${seq[@]}" --frames 9-12 --fps 24 --threads 1
has "^walk_0012.exr: 40x30, 2 spp, 2150 triangles"
has "^glint: frame 12 done \(4 of 4\), [0-9.]+ s, ETA 0.0 s$"
[ -f walk_0009.exr ] && [ -f walk_0012.exr ] && [ ! -e walk_0008.exr ] && [ ! -e walk_0013.exr ] &&
  pass || fail "sequence frames: $(ls walk_*)"
for f in 9 12; do
  t=$(python3 -c "print($f / 24)")  # The shortest text of the double, as glint:anim_time is.
  frame=$(printf 'walk_%04d.exr' $f)
  iinfo -v "$frame" | grep -q "glint:anim_time: \"$t\"" && pass ||
    fail "$frame records $(iinfo -v "$frame" | grep anim_time), not $t"
  "$glint" render "$anim" -o single_$f.exr "${seq[@]}" --anim-time "$t" --threads 2 -q &&
    cmp -s single_$f.exr "$frame" && pass || fail "frame $f of a sequence differs from --anim-time $t"
done
cmp -s walk_0009.exr walk_0010.exr && fail "two sequence frames are the same image" || pass
expect 0 "BVH built 4 times and refitted 0 times, " -- render "$anim" -o rebuilt_#.exr "${seq[@]}" --frames 9-12 --fps 24 --bvh-update rebuild
cmp -s rebuilt_12.exr walk_0012.exr && pass || fail "--bvh-update rebuild changed frame 12"
# KHR_animation_pointer (tests/data/gltf/animation_pointer.gltf) animates materials, a camera's
# lens and a light: a sequence reads them again per frame, and matches the single render.
ptr=$src/tests/data/gltf/animation_pointer.gltf
expect 0 "" -- render "$ptr" -o ptr_#.exr "${seq[@]}" --frames 3-5 --fps 8 -q
"$glint" render "$ptr" -o ptr_single.exr "${seq[@]}" --anim-time 0.5 -q 2>/dev/null &&
  cmp -s ptr_single.exr ptr_4.exr && pass || fail "frame 4 of the pointer sequence differs from --anim-time 0.5"
cmp -s ptr_3.exr ptr_5.exr && fail "the pointer animation changed nothing" || pass
# A file without a camera: one automatic view frames the whole animation, so every frame records
# the same camera, and a frame rendered alone is seen from where its sequence sees it.
nocam=$src/tests/data/gltf/animated_no_camera.gltf
expect 0 "" -- render "$nocam" -o nocam_#.exr "${seq[@]}" --frames 0-3 --fps 2 --animation all -q
[ "$(view nocam_0.exr to_world)" = "$(view nocam_3.exr to_world)" ] && pass ||
  fail "the automatic view moved during the sequence: $(view nocam_0.exr to_world) / $(view nocam_3.exr to_world)"
"$glint" render "$nocam" -o nocam_single.exr "${seq[@]}" --anim-time 1 --animation all -q &&
  cmp -s nocam_single.exr nocam_2.exr && pass || fail "frame 2 without a camera differs from --anim-time 1"
# One frame, a PNG, and the default 24 fps.
expect 0 "" -- render "$anim" -o one_#.png "${seq[@]}" --frames 18 -q
"$glint" render "$anim" -o one.png "${seq[@]}" --anim-time 0.75 -q && cmp -s one.png one_18.png &&
  pass || fail "--frames 18 differs from --anim-time 0.75"
# Usage errors, nothing written.
expect 2 "--frames needs a run of # in the output name for the frame number \(e.g. nohash_####.png\)" -- render "$anim" -o nohash.png --frames 0-3
expect 2 "--frames: expected F0-F1 or F" -- render "$anim" -o bad_#.png --frames 5-2
expect 2 "--frames: expected F0-F1 or F" -- render "$anim" -o bad_#.png --frames -3
expect 2 "--frames: expected F0-F1 or F" -- render "$anim" -o bad_#.png --frames 0-100000
expect 2 "--anim-time excludes --frames|--frames excludes --anim-time" -- render "$anim" -o bad_#.png --frames 0-3 --anim-time 1
expect 2 "--turntable excludes --frames|--frames excludes --turntable" -- render "$anim" -o bad_#.png --frames 0-3 --turntable 2
expect 2 "--fps requires --frames" -- render "$anim" -o bad_#.png --fps 30
expect 2 "--fps: expected a number above 0" -- render "$anim" -o bad_#.png --frames 0-3 --fps 0
expect 2 "--frames: renders one scene, not a batch" -- render "$anim" "$a" -o out/ --frames 0-3
expect 1 "animated.gltf: animation 'walk' does not exist" -- render "$anim" -o bad_#.png --frames 0-3 --animation walk
ls bad_* nohash* >/dev/null 2>&1 && fail "a refused sequence wrote something: $(ls bad_* nohash*)" || pass

finish
