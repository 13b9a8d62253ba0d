#!/usr/bin/env bash
# Noise-aware `glint check` end to end on real path-traced EXRs (their variance.R/G/B AOVs): the
# Cornell box's emissive-only scene rendered with other seeds passes, the same box with its
# light 3 % dimmer fails, and absolute (idiff) mode fails on mere noise.
# Usage: check_noise_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
glint=$1
src=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

cp "$src/scenes/cornell_box.gltf" box.gltf
# emissiveStrength 18.387 * 0.97; the scene is self-contained (data: URIs).
sed 's/"emissiveStrength": 18.387/"emissiveStrength": 17.835/' box.gltf > dim.gltf
cmp -s box.gltf dim.gltf && fail "dim.gltf is not dimmer: the scene changed?"
cat > m.json <<'JSON'
{"defaults": {"settings": {"res": "64x64", "spp": 16, "integrator": "path", "scene": 1,
                           "max-depth": 8},
              "thresholds": {"mode": "noise"}},
 "cases": [
  {"name": "golden", "scene": "box.gltf", "golden": "golden.exr", "settings": {"seed": 1}},
  {"name": "seed2", "scene": "box.gltf", "golden": "golden.exr", "settings": {"seed": 2}},
  {"name": "seed3", "scene": "box.gltf", "golden": "golden.exr", "settings": {"seed": 3}},
  {"name": "dimmer", "scene": "dim.gltf", "golden": "golden.exr", "settings": {"seed": 2}},
  {"name": "absolute", "scene": "box.gltf", "golden": "golden.exr", "settings": {"seed": 2},
   "thresholds": {"mode": "absolute"}}]}
JSON
out=$("$glint" check m.json --case golden --update --out out 2>&1)
grep -q '^blessed golden: wrote golden.exr$' <<<"$out" || fail "blessing the golden: $out"
out=$("$glint" check m.json --out out --report report.html 2>&1)
rc=$?
echo "$out"
[ "$rc" -eq 1 ] || fail "exit $rc, expected 1"
grep -qE '^PASS seed2  .* bias=' <<<"$out" || fail "another seed should pass in noise mode"
grep -qE '^PASS seed3  .* bias=' <<<"$out" || fail "another seed should pass in noise mode"
grep -qE '^FAIL dimmer  .*\(channel [RGB] is shifted by -[0-9.]+ standard errors\)$' <<<"$out" ||
  fail "a 3% dimmer light should fail on the shifted mean"
grep -qE '^FAIL absolute  .*of pixels differ by more than 0.02' <<<"$out" ||
  fail "absolute mode should fail on the noise alone"
# The report shows EXRs as PNGs tone-mapped by glint's writer: 8-bit RGB of the render's size.
for f in seed2.golden seed2.new dimmer.diff; do
  info=$(oiiotool --info "report_images/$f.png" 2>&1)
  grep -q '64 x   64, 3 channel, uint8 png' <<<"$info" || fail "report image $f.png: $info"
done
[ "$failed" -eq 0 ]
