#!/usr/bin/env bash
# End-to-end checks of the glint command line: exit codes (0 ok, 1 bad input, 2 bad usage),
# one-line errors that name the file, and outputs that are never created or clobbered on error.
# Usage: cli_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
source "$(dirname "$0")/cli_helpers.sh" "$@"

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
expect 1 "bad/invalid_json.gltf: " -- render "$data/bad/invalid_json.gltf" -o a.png
expect 1 "bad/index_out_of_range.gltf: accessor [0-9]+: index 3 exceeds vertex count 3" -- render "$data/bad/index_out_of_range.gltf" -o a.png
expect 1 "no camera named 'nope' \(the file has camera 0" -- render "$scene" -o a.png --camera nope
expect 1 "camera 7 does not exist" -- render "$scene" -o a.png --camera 7
[ -e a.png ] && fail "a failed render left a.png behind" || pass

# A failed render never touches an existing output.
echo previous > keep.png
expect 1 'no such file' -- render nope.gltf -o keep.png
[ "$(cat keep.png)" = previous ] && pass || fail "keep.png was clobbered"

# A good render: the stats line, a PNG of the asked size, no temporary files left.
expect 0 'ok.png: 40x30, 2 spp, 36 triangles, .* Mrays/s' -- render "$scene" -o ok.png --res 40x30 --spp 2
iinfo ok.png 2>/dev/null | grep -q '40 x   30, 3 channel, uint8 png' && pass || fail "ok.png: $(iinfo ok.png 2>&1)"
# --timings adds one line with every stage, even with --quiet.
expect 0 '^stages: load [0-9.]+ s, environment [0-9.]+ s, bvh [0-9.]+ s, render [0-9.]+ s, write [0-9.]+ s$' -- render "$scene" -o ok.png --res 40x30 --spp 2 -q --timings
hasnt 'Mrays/s'
[ "$(ls -A | grep -c tmp)" -eq 0 ] && pass || fail "temporary files left: $(ls -A)"

# EXR output carries the AOV channels.
expect 0 'ok.exr' -- render "$scene" -o ok.exr --res 40x30 --spp 1
iinfo -v ok.exr 2>/dev/null | grep -q 'channel list: R, G, B, A, Z, samples, N.X, N.Y, N.Z, P.X, P.Y, P.Z, albedo.R, albedo.G, albedo.B, variance.R, variance.G, variance.B' && pass ||
  fail "ok.exr channels: $(iinfo -v ok.exr 2>&1 | grep -i channel)"

# Same bits whatever the thread count.
"$glint" render "$src/scenes/default.gltf" -o t1.exr --res 64x36 --spp 3 --threads 1 -q &&
  "$glint" render "$src/scenes/default.gltf" -o t2.exr --res 64x36 --spp 3 --threads 2 -q &&
  idiff -a t1.exr t2.exr >/dev/null 2>&1 && pass || fail "renders with 1 and 2 threads differ"
# Pre-splitting changes only the BVH, never what rays hit.
"$glint" render "$src/scenes/default.gltf" -o split.exr --res 64x36 --spp 3 --split-budget 3 -q &&
  idiff -a -fail 0 -warn 0 t1.exr split.exr >/dev/null 2>&1 && pass ||
  fail "--split-budget changed the image"
expect 2 'split-budget' -- render "$scene" -o a.png --split-budget 17

# Film options: bad values are usage errors; transparency, budgets and adaptive sampling.
expect 2 'clamp: expected a number above 0' -- render "$scene" -o a.png --clamp -1
expect 2 'filter' -- render "$scene" -o a.png --filter lanczos
expect 2 'filter-radius: expected a number above 0 and at most 16' -- render "$scene" -o a.png --filter-radius 0
expect 2 'tonemap' -- render "$scene" -o a.png --tonemap filmic
expect 2 'noise: expected a number above 0 and at most 1' -- render "$scene" -o a.png --noise 0
expect 2 'noise' -- render "$scene" -o a.png --noise abc
expect 2 'time' -- render "$scene" -o a.png --time -5
expect 0 'Msamples/s, .* Mrays/s' -- render "$scene" -o ok.png --res 40x30 --spp 2 --clamp 4 --filter gaussian --filter-radius 2
expect 0 'ok.png' -- render "$scene" -o ok.png --res 40x30 --spp 1 --tonemap agx
expect 0 'ok.png' -- render "$scene" -o ok.png --res 40x30 --spp 1 --tonemap aces
expect 0 'tr.png' -- render "$src/scenes/textured.gltf" -o tr.png --res 40x30 --spp 2 --transparent
iinfo tr.png 2>/dev/null | grep -q '40 x   30, 4 channel, uint8 png' && pass || fail "tr.png: $(iinfo tr.png 2>&1)"
# The sky is see-through: alpha reaches 0 in the PNG and the EXR; opaque renders have A = 1.
oiiotool tr.png --printstats 2>/dev/null | grep -q 'Stats Min: .* 0 (of 255)' && pass || fail "tr.png has no transparent pixel"
"$glint" render "$src/scenes/textured.gltf" -o tr.exr --res 40x30 --spp 2 --transparent -q &&
  oiiotool tr.exr --ch A --printstats 2>/dev/null | grep -q 'Stats Min: 0.000000' && pass || fail "tr.exr has no A = 0"
"$glint" render "$src/scenes/textured.gltf" -o op.exr --res 40x30 --spp 2 -q &&
  oiiotool op.exr --ch A --printstats 2>/dev/null | grep -q 'Stats Min: 1.000000' && pass || fail "op.exr is not opaque"
out=$("$glint" render "$src/scenes/default.gltf" -o budget.exr --res 32x18 --time 0.2 --threads 2 2>&1)
n=$(sed -n 's/^time budget .*: [0-9]* passes, \([0-9]*\) spp.*/\1/p' <<<"$out")
if [ -z "$n" ]; then
  fail "--time printed no spp line: $out"
else
  "$glint" render "$src/scenes/default.gltf" -o same.exr --res 32x18 --spp "$n" --threads 1 -q &&
    idiff -a budget.exr same.exr >/dev/null 2>&1 && pass || fail "--time ($n spp) differs from --spp $n"
fi
expect 0 'adaptive sampling: .* samples per pixel on average' -- render "$scene" -o ad.png --res 24x18 --noise 0.1 --spp 128
# Filters, adaptive sampling and transparency keep the bits independent of the thread count.
flags=(--res 48x27 --spp 64 --filter mitchell --noise 0.1 --transparent --clamp 8 -q)
"$glint" render "$src/scenes/textured.gltf" -o f1.exr "${flags[@]}" --threads 1 &&
  "$glint" render "$src/scenes/textured.gltf" -o f2.exr "${flags[@]}" --threads 2 &&
  idiff -a f1.exr f2.exr >/dev/null 2>&1 && pass || fail "film options: 1 and 2 threads differ"

# glint info lists what was loaded, including what was skipped.
expect 0 'triangles +36' -- info "$scene"
expect 0 'cameras +3' -- info "$src/scenes/multi_camera.gltf"
expect 0 'mode (POINTS|LINES) skipped' -- info "$data/points_lines.gltf"
expect 1 'no such file' -- info nope.gltf
# The supported extensions a file uses and each material's features.
expect 0 '^  extensions  5 \(1 required, 1 not supported\)$' -- info "$data/material_extensions.gltf"
expect 0 '^    KHR_materials_transmission  required  supported$' -- info "$data/material_extensions.gltf"
expect 0 '^    EXT_glint_unknown           used      not supported$' -- info "$data/material_extensions.gltf"
# A file that requires an extension glint does not read is described, not refused.
expect 0 '^  cannot render: required extension KHR_techniques_webgl is not supported$' -- info "$data/bad/required_extension.gltf"
expect 0 "^    0: 'everything' metallic 0.5, roughness 0.8, metallic-roughness tex, normal map \(scale 0.5\), occlusion \(strength 0.25\), ior 1.33, specular 0.5 tex, colour \(1, 0.5, 0.25\) tex, transmission 0.75 tex \(volume\), thickness 0.2$" -- info "$data/material_extensions.gltf"
expect 0 "^    1: 'thin_glass' .*transmission 1 \(thin-walled\)$" -- info "$data/material_extensions.gltf"
expect 0 '^  extensions  \(none\)$' -- info "$data/triangle_datauri.gltf"
expect 0 "^    0: 'oil' .*iridescence 0.8 tex, film ior 1.45, thickness 150-650 nm tex$" -- info "$data/iridescence.gltf"
expect 0 "^    0: 'brushed' .*anisotropy 0.6 tex, rotation 1.25 rad$" -- info "$data/anisotropy.gltf"
expect 0 "^    0: 'leaf' .*diffuse transmission 0.75 tex, colour \(1, 0.5, 0.25\) tex$" -- info "$data/diffuse_transmission_dispersion.gltf"
expect 0 "^    3: 'prism' .*thickness 1, dispersion 0.5$" -- info "$data/diffuse_transmission_dispersion.gltf"

# The bad-input corpus (tests/data/gltf/bad/), a representative subset; the GoogleTest suite
# GltfBadInput covers every file. A fatal case exits 1 with exactly one line, "glint: error:
# <file>: <where>: <what>", creates no output and leaves an existing one byte-identical.
cp ok.png previous.png
fatal() { # fatal NAME MESSAGE: NAME under tests/data/gltf; MESSAGE starts the text after the file
  local name=$1 message=$2 out rc
  rm -f fresh.png
  out=$("$glint" render "$data/$name" -o fresh.png --res 16x12 --spp 1 2>&1)
  rc=$?
  if [ "$rc" -ne 1 ]; then
    fail "$name: exit $rc, expected 1; output: $out"
  elif [ "$(wc -l <<<"$out")" -ne 1 ] || ! grep -qF -- "glint: error: $data/$name: $message" <<<"$out"; then
    fail "$name: expected the one line 'glint: error: $data/$name: $message...'; output: $out"
  elif [ -e fresh.png ]; then
    fail "$name: the failed render created fresh.png"
  else
    pass
  fi
  cp previous.png kept.png
  "$glint" render "$data/$name" -o kept.png --res 16x12 --spp 1 >/dev/null 2>&1
  cmp -s kept.png previous.png && pass || fail "$name: the failed render changed kept.png"
}
fatal bad/truncated.glb 'GLB header: length 824 bytes, but the file has only 549 (truncated)'
fatal bad/bad_magic.glb "GLB header: magic 'glTX', expected 'glTF'"
fatal bad/chunk_past_end.glb 'GLB chunk 1 (BIN): 116 bytes from byte 716 run past the end of the file'
fatal bad/accessor_offset_wraps.gltf 'accessor 0: needs bytes 18446744073709551600 to 18446744073709551600 + 48'
fatal bad/index_count_huge.gltf 'accessor 2: needs bytes 0 to 1073741820 of bufferView 2, which has 12'
fatal bad/missing_bin.gltf 'File not found : missing_bin.bin'
fatal bad/two_parents.gltf 'node 3 has two parents, nodes 1 and 2'
fatal bad/camera_xmag_zero.gltf 'camera 0: orthographic xmag 0 must be finite and non-zero'
fatal bad/required_extension.gltf 'required extension KHR_techniques_webgl is not supported'

# A recoverable case warns (once), renders the good triangles and drops no NaN samples.
recoverable() { # recoverable NAME TRIANGLES [WARNING]
  local name=$1 triangles=$2 warning=${3:-} out rc
  rm -f fresh.png
  out=$("$glint" render "$data/$name" -o fresh.png --res 16x12 --spp 2 2>&1)
  rc=$?
  if [ "$rc" -ne 0 ]; then
    fail "$name: exit $rc, expected 0; output: $out"
  elif [ -n "$warning" ] && [ "$(grep -cF -- "glint: warning: $data/$name: $warning" <<<"$out")" -ne 1 ]; then
    fail "$name: expected one warning '$warning'; output: $out"
  elif [ -z "$warning" ] && grep -q 'warning' <<<"$out"; then
    fail "$name: unexpected warning; output: $out"
  elif ! grep -q "^fresh.png: 16x12, 2 spp, $triangles triangles" <<<"$out" || grep -q 'dropped' <<<"$out"; then
    fail "$name: expected $triangles triangles and no dropped samples; output: $out"
  elif [ ! -s fresh.png ]; then
    fail "$name: no image written"
  else
    pass
  fi
}
recoverable bad/warn_missing_image.gltf 2 "image 0 'missing.png': file not found; texture ignored"
recoverable bad/warn_garbage_image.gltf 2 "image 0 'garbage.png': unrecognised image format"
recoverable bad/warn_huge_image.gltf 2 "image 0 'huge.png': image size 1000000x1000000 is too large"
recoverable bad/warn_nan_positions.gltf 3 'mesh 0 primitive 1: 3 triangles with NaN or infinite positions skipped'
recoverable bad/warn_camera_xmag_negative.gltf 2 'camera 0: orthographic xmag -2 is negative'
recoverable bad/degenerate_triangles.gltf 6
# An unsupported extension that is used but not required: one warning, and the file renders.
recoverable material_extensions.gltf 4 'extension EXT_glint_unknown is not supported; ignored'

# Animation (tests/data/gltf/animated.gltf): usage errors, the listing, and that --anim-time poses
# the nodes: the camera's dolly and the mover's slide change the image, and t = 0, where every
# first key equals its node's own transform, renders bit for bit what no flag renders.
anim=$data/animated.gltf
expect 2 'anim-time: expected a finite number from 0' -- render "$anim" -o a.png --anim-time -1
expect 2 'anim-time: expected a finite number from 0' -- render "$anim" -o a.png --anim-time nan
expect 2 '--animation: requires --anim-time or --frames' -- render "$anim" -o a.png --animation 1
expect 1 "animated.gltf: animation 'walk' does not exist \(the file has animation 0 'slide', animation 1 'spin', animation 2 'dolly', animation 3 'morph'\)" -- render "$anim" -o a.png --anim-time 1 --animation walk
expect 1 "anim_nan_input.gltf: animation 0 'slide' channel 0 sampler 0: input time 1 is nan" -- render "$data/bad/anim_nan_input.gltf" -o a.png --anim-time 1
[ -e a.png ] && fail "a failed animated render left a.png behind" || pass
expect 0 "^    0: 'slide' 3 s, 2 channels, 1 node: translation, scale$" -- info "$anim"
has "^    1: 'spin' 1 s, 1 channel, 1 node: rotation$"
has "^  animations  4$"
"$glint" render "$anim" -o still.exr --res 48x32 --spp 2 -q &&
  "$glint" render "$anim" -o t0.exr --res 48x32 --spp 2 -q --anim-time 0 --animation all &&
  idiff -a -fail 0 -warn 0 still.exr t0.exr >/dev/null 2>&1 && pass ||
  fail "--anim-time 0 changed the image of a file whose first keys are its nodes' transforms"
"$glint" render "$anim" -o t1.exr --res 48x32 --spp 2 -q --anim-time 1.5 --animation all &&
  ! idiff -a -fail 0 -warn 0 still.exr t1.exr >/dev/null 2>&1 && pass ||
  fail "--anim-time 1.5 did not change the image"

# Material variants (tests/data/gltf/variants.gltf): info lists them, an unknown one is an
# error (exit 1, as an unknown camera or animation) naming the file and listing them, and choosing one changes the materials.
var=$data/variants.gltf
expect 1 "variants.gltf: variant 'green' does not exist \(the file has variant 0 'red', variant 1 'blue', variant 2\)" -- render "$var" -o v.png --variant green
[ -e v.png ] && fail "a render of an unknown variant left v.png behind" || pass
expect 0 "^  variants    3$" -- info "$var"
has "^    1: 'blue'$"
expect 1 "variant_index_missing.gltf: mesh 0 primitive 0: KHR_materials_variants mapping 0: variant 3 does not exist" -- render "$data/bad/variant_index_missing.gltf" -o v.png
"$glint" render "$var" -o v.png --res 8x8 --spp 1 -q --variant blue && [ -s v.png ] && pass ||
  fail "--variant blue did not render"

# bench --embree-robust: a third kernel with its own ratios where the build has Embree, and a
# usage error naming what is missing where it has none.
if "$glint" bench "$scene" --res 8x8 --repeat 1 --json 2>/dev/null | grep -q '"embree":null'; then
  expect 2 '--embree-robust needs Embree 3, and this build has none' -- bench "$scene" --res 8x8 --repeat 1 --embree-robust
else
  expect 0 '"ratio_robust":\{"build"' -- bench "$scene" --res 8x8 --repeat 1 --embree-robust --json
  expect 0 'vs robust' -- bench "$scene" --res 8x8 --repeat 1 --embree-robust
  has '^shadow Mrays/s( +[0-9.]+){3}( +[0-9.]+x){2}$'
fi

finish
