#!/usr/bin/env bash
# `glint check` end to end: exit codes (0 all pass, 1 a failure, 2 a bad manifest), the per-case
# lines, JUnit and HTML outputs, render failures, --update / --all, --jobs and the directory
# convention. Small renders of the bundled scenes only.
# Usage: check_cli_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
# shellcheck source=../app/cli_helpers.sh
source "$(dirname "$0")/../app/cli_helpers.sh" "$@"
# Runs without --out render into a new temporary folder: keep those in the work folder, which
# the next run empties, rather than in /tmp for good.
export TMPDIR=$work/tmp
mkdir -p "$TMPDIR"

scenes=$src/scenes
# Goldens at 48x27, 2 spp: one of default, one of textured.
mkdir goldens
"$glint" render "$scenes/default.gltf" -o goldens/default.png --res 48x27 --spp 2 --quiet
"$glint" render "$scenes/textured.gltf" -o goldens/textured.png --res 48x27 --spp 2 --quiet
cp goldens/default.png goldens/default.orig.png

cat > m.json <<JSON
{"defaults": {"settings": {"res": "48x27", "spp": 2}},
 "cases": [
  {"name": "same", "scene": "$scenes/default.gltf", "golden": "goldens/default.png"},
  {"name": "changed", "scene": "$scenes/textured.gltf", "golden": "goldens/default.png",
   "thresholds": {"failpercent": 1}}]}
JSON

expect 1 '^FAIL changed  mean=[0-9.e-]+ rms=.* max=.* psnr=[0-9.]+ failed=[0-9]+/1296  \(.* of pixels differ by more than 0.02 \(allowed 1%\)\)$' \
  -- check m.json --out out --junit junit.xml --report rep/index.html
has '^PASS same  mean=0 rms=0 max=0 at 0,0 psnr=inf failed=0/1296$'
has '^1 failed, 0 warned, 1 passed of 2; renders in out$'
has '^report: rep/index.html \(5 images beside it\)$'
has '^junit: junit.xml$'
[ -s out/changed.diff.png ] && pass || fail "no diff heat map for the failing case"
[ -e out/same.diff.png ] && fail "a diff was written for a passing case" || pass
grep -q '<testsuite name="glint check: m.json" tests="2" failures="1" errors="0"' junit.xml && pass ||
  fail "junit.xml: $(cat junit.xml)"
grep -q '<failure message="[0-9.]*% of pixels differ by more than 0.02 (allowed 1%)">mean=' junit.xml &&
  pass || fail "junit.xml has no failure with metrics: $(cat junit.xml)"
for f in same.golden same.new changed.golden changed.new changed.diff; do
  [ -s "rep/index_images/$f.png" ] && pass || fail "report image $f.png missing"
  grep -q "src=\"index_images/$f.png\"" rep/index.html && pass || fail "report does not link $f.png"
done
if command -v python3 >/dev/null; then  # Well-formed XML, where Python is there to parse it.
  python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' junit.xml && pass ||
    fail "junit.xml is not well-formed XML"
fi
# Failures first in the report.
[ "$(grep -o 'id="[a-z]*"' rep/index.html | tr '\n' ' ')" = 'id="changed" id="same" ' ] && pass ||
  fail "report order: $(grep -o 'id="[a-z]*"' rep/index.html)"

# The same with two cases at once, and only the passing case.
expect 1 '^FAIL changed' -- check m.json --jobs 2
has '^PASS same'
expect 0 '^PASS same' -- check m.json --case same --case same
[ "$(grep -c '^PASS same' <<<"$out")" -eq 1 ] && pass || fail "--case twice ran the case twice"
expect 2 '^glint: error: m.json: --case nope: no such case$' -- check m.json --case nope

# Manifest errors: one line naming manifest, case and key; exit 2; nothing rendered.
bad() {  # bad JSON PATTERN
  echo "$1" > bad.json
  expect 2 "^glint: error: bad.json: $2\$" -- check bad.json --out bad_out
  [ "$(echo "$out" | wc -l)" -le 2 ] && pass || fail "more than a line or two: $out"
}
case='"name": "c", "scene": "'$scenes'/default.gltf", "golden": "goldens/default.png"'
bad "{\"cases\": [{$case, \"thresholds\": {\"fial\": 1}}]}" "case 'c': thresholds.fial: unknown key"
bad "{\"cases\": [{$case, \"settings\": {\"spp\": true}}]}" "case 'c': settings.spp: expected an integer, got true"
bad "{\"cases\": [{$case, \"settings\": {\"res\": \"0x5\"}}]}" "case 'c': settings: --res: expected WxH with sizes 1 to 32768, got '0x5'"
bad '{"cases": [{"name": "c", "scene": "nope.gltf", "golden": "goldens/default.png"}]}' \
  "case 'c': scene: file not found: nope.gltf"
[ -e bad_out/c.png ] && fail "a bad manifest rendered" || pass
cat > clash.json <<JSON
{"cases": [{"name": "default", "scene": "$scenes/default.gltf", "golden": "goldens/default.png"}]}
JSON
expect 2 "^glint: error: --out goldens: the new render of 'default' would overwrite its golden goldens/default.png$" \
  -- check clash.json --out goldens
cmp -s goldens/default.png goldens/default.orig.png && pass || fail "--out clobbered a golden"
# Every value flag of `glint render` (but the ones check owns, and a sequence's, as a case is one
# image: its anim-time picks the frame) is a manifest setting, end to end:
# tests/app/render_flags_test.cpp checks the render flag table itself.
flags=$("$glint" render --help | grep -oE '^ +--[a-z-]+' | grep -oE -- '--[a-z-]+' | sort -u)
[ -n "$flags" ] && pass || fail "no flags found in glint render --help"
for flag in $flags; do
  case $flag in --save-partial | --timings | --format | --frames | --fps | --bvh-update) continue ;; esac
  echo "{\"cases\": [{$case, \"settings\": {\"${flag#--}\": {}}}]}" > flag.json
  msg=$("$glint" check flag.json 2>&1)
  grep -q "settings.${flag#--}: expected " <<<"$msg" && pass ||
    fail "render flag $flag is not a manifest setting: $msg"
done
expect 2 'manifest' -- check
expect 2 'jobs' -- check m.json --jobs 0
expect 2 'all requires --update' -- check m.json --all

# A render that fails is a failed case with the render's message, and is never blessed.
cat > broken.json <<JSON
{"cases": [{"name": "broken", "scene": "$src/tests/data/gltf/bad/invalid_json.gltf",
            "golden": "goldens/default.png", "settings": {"res": "48x27"}}]}
JSON
expect 1 "^FAIL broken  \(render failed \(exit 1\): glint: error: .*bad/invalid_json.gltf: .*\[log: .*broken.log\]\)$" \
  -- check broken.json --junit broken.xml
grep -q '<error message="render failed' broken.xml && pass || fail "broken.xml: $(cat broken.xml)"
expect 1 "not blessing 'broken': its render failed" -- check broken.json --update
cmp -s goldens/default.png goldens/default.orig.png && pass || fail "a failed render was blessed"

# --update blesses only the failing case, naming the file; then everything passes.
expect 0 "^blessed changed: wrote goldens/default.png$" -- check m.json --update
hasnt '^blessed same'
cmp -s goldens/default.png goldens/default.orig.png && fail "golden not rewritten" || pass
expect 1 '^FAIL same' -- check m.json  # Both cases shared the golden: now "same" differs.
expect 0 "^blessed same: wrote goldens/default.png$" -- check m.json --update --all
has "^blessed changed: wrote goldens/default.png$"
cmp -s goldens/default.png goldens/textured.png && pass || fail "--all did not bless 'changed' last"

# A new case without a golden yet: an error, unless blessing creates it.
cat > new.json <<JSON
{"cases": [{"name": "fresh", "scene": "$scenes/default.gltf", "golden": "goldens/fresh.exr",
            "settings": {"res": "48x27", "spp": 2}}]}
JSON
expect 2 "case 'fresh': golden: file not found" -- check new.json
expect 0 "^blessed fresh: wrote goldens/fresh.exr$" -- check new.json --update
expect 0 '^PASS fresh' -- check new.json

# The directory convention: X.gltf beside X.golden.png, settings in X.check.json.
mkdir dir
cp "$scenes/default.gltf" dir/room.gltf
cp -r "$scenes/textures" dir/
cp goldens/default.orig.png dir/room.golden.png
echo '{"settings": {"res": "48x27", "spp": 2}}' > dir/room.check.json
cp "$scenes/default.gltf" dir/unrelated.gltf
expect 0 '^PASS room  mean=0 ' -- check dir
hasnt unrelated
echo '{"settings": {"res": "48x27", "spp": 3}}' > dir/room.check.json
expect 1 '^FAIL room' -- check dir
has "renders in $TMPDIR/glint-check-[A-Za-z0-9]{6}$"  # No --out: a new folder in TMPDIR.

finish
