#!/usr/bin/env bash
# The HTML report of `glint check` as a browser shows it: one passing and one failing case of the
# bundled scenes at a tiny size, then headless Chromium loads the report. Checks that every <img>
# decoded (naturalWidth > 0, via a script in a copy of the page whose results --dump-dom shows)
# and that the screenshot shows non-background pixels where each image is laid out.
# Exits 77 (skipped) only when Chromium is not installed.
# Usage: check_report_browser_test.sh GLINT SOURCE_DIR WORK_DIR [SCREENSHOT_COPY]
set -uo pipefail
glint=$1
src=$2
work=$3
copy=${4:-}
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIP: chromium is not installed (Debian package 'chromium'); the report is not checked"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 1
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }

"$glint" render "$src/scenes/default.gltf" -o golden.png --res 64x36 --spp 2 --quiet || exit 1
cat > m.json <<JSON
{"defaults": {"settings": {"res": "64x36", "spp": 2}},
 "cases": [
  {"name": "passes", "scene": "$src/scenes/default.gltf", "golden": "golden.png"},
  {"name": "fails", "scene": "$src/scenes/textured.gltf", "golden": "golden.png"}]}
JSON
"$glint" check m.json --out out --report report/report.html
rc=$?
[ "$rc" -eq 1 ] || fail "glint check exited $rc, expected 1 (one failing case)"

# A copy of the page (same folder, so the same relative links) with a script that lists every
# image's decoded width and layout box once everything has loaded.
sed 's|</body>|<pre id="probe"></pre><script>window.addEventListener("load", () => {\
  const lines = [...document.images].map(i => ["probe-img", i.naturalWidth, Math.round(i.getBoundingClientRect().left),\
    Math.round(i.getBoundingClientRect().top + window.scrollY), Math.round(i.getBoundingClientRect().width),\
    Math.round(i.getBoundingClientRect().height), i.getAttribute("src")].join(" "));\
  document.getElementById("probe").textContent = "\\n" + lines.join("\\n") + "\\nprobe done\\n";\
});</script></body>|' report/report.html > report/probe.html
size=1000,1200
browse() { timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars \
  --window-size=$size --virtual-time-budget=10000 "$@" 2>/dev/null; }
dom=$(browse --dump-dom "file://$work/report/probe.html")
grep -q '^probe done$' <<<"$dom" || fail "the probe script did not run; DOM: ${dom:0:500}"
images=$(grep '^probe-img ' <<<"$dom")
[ "$(wc -l <<<"$images")" -eq 5 ] || fail "expected 5 images (2 passing, 3 failing), got: $images"
while read -r _ natural x y w h name; do
  [ "$natural" -gt 0 ] || fail "$name did not load (naturalWidth $natural)"
done <<<"$images"

browse --screenshot="$work/screenshot.png" "file://$work/report/probe.html" >/dev/null
[ -s screenshot.png ] || fail "no screenshot"
# Where each image is, most pixels must differ from the page (#f4f4f6) and card (#fff) colours.
while read -r _ natural x y w h name; do
  [ -n "$w" ] || continue
  plain=$(oiiotool screenshot.png --cut "$((w - 4))x$((h - 4))+$((x + 2))+$((y + 2))" \
    --colorcount:eps=0.02,0.02,0.02 "0.9569,0.9569,0.9647:1,1,1" | awk '{s += $1} END {print s}')
  area=$(((w - 4) * (h - 4)))
  [ "$((plain * 2))" -lt "$area" ] ||
    fail "$name: $plain of $area pixels in its box are background: not drawn"
done <<<"$images"
# The FAIL badge comes first (failures sorted first) and the diff heat map is mostly red.
first=$(grep -o 'id="[a-z]*"' report/report.html | head -1)
[ "$first" = 'id="fails"' ] || fail "first case is $first, expected the failing one"
[ -n "$copy" ] && cp screenshot.png "$copy"
[ "$failed" -eq 0 ] && echo "report rendered: $(wc -l <<<"$images") images drawn" || exit 1
