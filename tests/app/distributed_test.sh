#!/usr/bin/env bash
# Rendering one frame in parts (--tile, --region) and assembling it with glint merge: the merged
# EXR must equal a full render bit for bit, and merge must refuse parts that do not fit.
# Usage: distributed_test.sh GLINT SOURCE_DIR WORK_DIR [serial|parallel]
#   serial:   parts one after another, plus the refusals;
#   parallel: parts run by GNU parallel -j2 (exit 77, CTest's skip, when it is not installed).
set -uo pipefail
mode=${4:-serial}
# shellcheck source=cli_helpers.sh
source "$(dirname "$0")/cli_helpers.sh" "$@"

# The path tracer with a fixed seed: every pixel's noise depends on (seed, x, y, sample), so a
# part rendered with the wrong coordinates or settings cannot pass for the right one.
scene=$src/scenes/cornell_box.gltf
common=(--res 64x36 --integrator path --max-depth 3 -q)
settings=("${common[@]}" --spp 2 --seed 5)

# same_pixels A B: every channel of every pixel equal (idiff with all thresholds at 0).
same_pixels() { idiff -fail 0 -failpercent 0 -hardfail 0 -warn 0 "$1" "$2" >/dev/null 2>&1; }

"$glint" render "$scene" -o full.exr "${settings[@]}" || fail "full render failed"

if [ "$mode" = parallel ]; then
  if ! command -v parallel >/dev/null; then
    echo "SKIP: GNU parallel is not installed (Debian package 'parallel')"
    exit 77
  fi
  # As docs/farm.md shows: one job per tile, two at a time, then one merge.
  parallel -j2 --halt now,fail=1 "$glint" render "$scene" -o part_{}.exr "${settings[@]}" \
    --threads 1 --tile {}/4 ::: 0 1 2 3 || fail "parallel renders failed"
  expect 0 'merged.exr: 64x36 from 4 parts' -- merge part_*.exr -o merged.exr
  same_pixels full.exr merged.exr && pass || fail "parts rendered by parallel differ from the full render"
  finish
  exit
fi

# Four tiles (a 2x2 grid of 32x18 on a 64x36 frame), rendered with different thread counts.
for i in 0 1 2 3; do
  "$glint" render "$scene" -o tile$i.exr "${settings[@]}" --threads $((i % 2 + 1)) --tile $i/4 ||
    fail "tile $i failed"
done
header=$(iinfo -v tile3.exr 2>&1)
grep -q '32 x   18, 18 channel, float openexr' <<<"$header" && pass || fail "tile3.exr size: $header"
grep -q 'pixel data origin: x=32, y=18' <<<"$header" && pass || fail "tile3.exr data window: $header"
grep -q 'full/display size: 64 x 36' <<<"$header" && pass || fail "tile3.exr display window: $header"
grep -q 'glint:spp: "2"' <<<"$header" && pass || fail "tile3.exr settings: $header"
grep -q 'glint:scene: "cornell_box.gltf, [0-9]* bytes, fnv1a64 [0-9a-f]\{16\}"' <<<"$header" && pass ||
  fail "tile3.exr scene identity: $header"

# Merged in any order: the full render's bits, a full data window, the settings kept.
expect 0 'merged.exr: 64x36 from 4 parts' -- merge tile2.exr tile0.exr tile3.exr tile1.exr -o merged.exr
same_pixels full.exr merged.exr && pass || fail "merged.exr differs from full.exr"
merged=$(iinfo -v merged.exr 2>&1)
grep -q '64 x   36, 18 channel, float openexr' <<<"$merged" && ! grep -q 'pixel data origin' <<<"$merged" &&
  grep -q 'glint:integrator: "path"' <<<"$merged" && pass || fail "merged.exr header: $merged"
# The comparison can fail: another seed's render is not the same image.
"$glint" render "$scene" -o seed6.exr "${common[@]}" --spp 2 --seed 6 && [ -e seed6.exr ] &&
  ! same_pixels full.exr seed6.exr && pass || fail "renders with seeds 5 and 6 compare equal"

# --region parts of uneven sizes do the same; PNG from merge equals glint render's PNG.
"$glint" render "$scene" -o band0.exr "${settings[@]}" --region 0,0,64,7 &&
  "$glint" render "$scene" -o band1.exr "${settings[@]}" --region 0,7,50,36 &&
  "$glint" render "$scene" -o band2.exr "${settings[@]}" --region 50,7,64,36 || fail "region renders failed"
expect 0 'bands.exr: 64x36' -- merge band0.exr band1.exr band2.exr -o bands.exr
same_pixels full.exr bands.exr && pass || fail "bands.exr differs from full.exr"
"$glint" render "$scene" -o full.png "${settings[@]}" --exposure 1.5 --tonemap none
for i in 0 1; do
  "$glint" render "$scene" -o png$i.exr "${settings[@]}" --exposure 1.5 --tonemap none --tile $i/2
done
expect 0 'merged.png: 64x36 from 2 parts' -- merge png0.exr png1.exr -o merged.png
same_pixels full.png merged.png && pass || fail "merged.png differs from full.png"
# A PNG region holds just the region's pixels.
"$glint" render "$scene" -o region.png "${settings[@]}" --region 3,4,13,9
iinfo region.png 2>/dev/null | grep -q '10 x    5, 3 channel, uint8 png' && pass ||
  fail "region.png: $(iinfo region.png 2>&1)"

# The Slurm scripts' own logic, outside Slurm: the variables an array task of --array=0-1 sees.
# (Slurm itself is not run.)
for i in 0 1; do
  GLINT=$glint SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=0 \
    SLURM_ARRAY_TASK_MAX=1 SLURM_CPUS_PER_TASK=1 \
    bash "$src/scripts/cluster/slurm-render.sh" "$scene" slurm_parts "${settings[@]}" ||
    fail "slurm-render.sh task $i failed"
done
GLINT=$glint bash "$src/scripts/cluster/slurm-merge.sh" slurm_parts slurm.exr >/dev/null &&
  same_pixels full.exr slurm.exr && pass || fail "slurm-render.sh/slurm-merge.sh frame differs"

# Refusals: exit 1, a line naming the part and the problem, no output written.
expect 1 'gap: no part covers pixels x=32..63, y=0' -- merge tile0.exr tile2.exr tile3.exr -o bad.exr
"$glint" render "$scene" -o top.exr "${settings[@]}" --region 0,0,64,18
expect 1 'top.exr and tile1.exr overlap in pixels 32,0,64,18' -- merge top.exr tile1.exr tile2.exr tile3.exr -o bad.exr
expect 1 'tile0.exr and tile0.exr overlap' -- merge tile0.exr tile0.exr tile1.exr tile2.exr tile3.exr -o bad.exr
"$glint" render "$scene" -o spp3.exr "${common[@]}" --spp 3 --seed 5 --tile 3/4
expect 1 "spp3.exr: glint:spp is '3' but tile0.exr has '2'" -- merge tile0.exr tile1.exr tile2.exr spp3.exr -o bad.exr
"$glint" render "$src/scenes/default.gltf" -o other_scene.exr "${settings[@]}" --tile 3/4
expect 1 "other_scene.exr: glint:scene is 'default.gltf, " -- merge tile0.exr tile1.exr tile2.exr other_scene.exr -o bad.exr
# Parts whose recorded view differs (as from a glint whose automatic framing changed) do not merge.
oiiotool tile3.exr --attrib glint:camera_projection "perspective yfov 1" -o moved.exr
expect 1 "moved.exr: glint:camera_projection is 'perspective yfov 1' but tile0.exr has 'perspective yfov " -- merge tile0.exr tile1.exr tile2.exr moved.exr -o bad.exr
"$glint" render "$scene" -o wide.exr --res 66x36 --spp 2 --integrator path --max-depth 3 --seed 5 -q --tile 3/4
expect 1 'wide.exr: display window 0,0,66,36 differs' -- merge tile0.exr tile1.exr tile2.exr wide.exr -o bad.exr
expect 1 'region.png: not an EXR file' -- merge region.png -o bad.exr
expect 1 'nope.exr: cannot read image' -- merge tile0.exr nope.exr -o bad.exr
# A part claiming a 32768x32768 frame (18 float channels: 72 GiB) is refused up front, unless
# this machine really has that much memory free.
oiiotool tile0.exr --fullsize 32768x32768 -o huge.exr
if [ "$(awk '/MemAvailable/ { print $2 }' /proc/meminfo)" -lt $((44 << 20)) ]; then
  expect 1 'huge.exr: merging the 32768x32768 frame needs about 73728 MiB but only' -- merge huge.exr -o bad.exr
fi
[ -e bad.exr ] && fail "a refused merge wrote bad.exr" || pass
echo previous > keep.exr
expect 1 'gap' -- merge tile0.exr -o keep.exr
[ "$(cat keep.exr)" = previous ] && pass || fail "a refused merge clobbered keep.exr"

# Usage errors: exit 2.
expect 2 'reaches outside the 64x36 frame' -- render "$scene" -o bad.exr "${settings[@]}" --region 0,0,65,36
expect 2 'region' -- render "$scene" -o bad.exr "${settings[@]}" --region 4,4,4,8
expect 2 'excludes' -- render "$scene" -o bad.exr "${settings[@]}" --region 0,0,4,4 --tile 0/2
expect 2 'tile' -- render "$scene" -o bad.exr "${settings[@]}" --tile 4/4
expect 2 'cannot be cut into 37 tiles' -- render "$scene" -o bad.exr --res 6x6 -q --tile 0/37
expect 2 'overwrite the input part' -- merge tile0.exr -o tile0.exr
expect 2 'parts' -- merge -o bad.exr
[ -e bad.exr ] && fail "a usage error wrote bad.exr" || pass
[ "$(ls -A | grep -c tmp)" -eq 0 ] && pass || fail "temporary files left: $(ls -A)"

finish
