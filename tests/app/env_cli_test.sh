#!/usr/bin/env bash
# End-to-end checks of the environment flags: --env none|R,G,B|sky|FILE, --env-intensity,
# --env-rotate, --sun-elevation. Exit codes: 0 ok, 1 unreadable map, 2 bad usage.
# Usage: env_cli_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
source "$(dirname "$0")/cli_helpers.sh" "$@"

lit=$src/scenes/cornell_box.gltf                # Has a point light.
unlit=$src/tests/data/gltf/fan.gltf              # Has no lights at all.
small=(--res 24x16 --spp 2)

# Usage errors: exit 2, the flag named, nothing written.
expect 2 "--env: expected none, sky, R,G,B" -- render "$lit" -o a.png --env -1,0,0
expect 2 "--env: expected" -- render "$lit" -o a.png --env 1,1
expect 2 "--env: expected" -- render "$lit" -o a.png --env nan,0,0
expect 2 "--env-intensity: expected a finite number" -- render "$lit" -o a.png --env-intensity -1
expect 2 "--env-intensity: expected a finite number" -- render "$lit" -o a.png --env-intensity nan
expect 2 "--env-rotate: expected a finite number" -- render "$lit" -o a.png --env-rotate inf
expect 2 "--sun-elevation: expected a finite number" -- render "$lit" -o a.png --sun-elevation 91
[ -e a.png ] && fail "a usage error left a.png behind" || pass

# An unreadable map: exit 1 with one line naming the file; no output.
expect 1 "^glint: error: nope.hdr: no such file$" -- render "$lit" -o a.png --env nope.hdr
echo "not an image" > garbage.exr
out=$("$glint" render "$lit" -o a.png --env garbage.exr 2>&1)
[ $? -eq 1 ] && [ "$(wc -l <<<"$out")" -eq 1 ] && grep -q "^glint: error: garbage.exr: " <<<"$out" &&
  pass || fail "garbage.exr: $out"
[ -e a.png ] && fail "a failed render left a.png behind" || pass

# The default: the studio lights every scene (lit or not, nothing announced) in front of a grey
# backdrop of linear 0.16; --background and --env change what escaped camera rays show.
corner_is() {  # corner_is IMAGE R G B A: the top-left pixel within 1e-4, or a failure
  local stats
  stats=$(oiiotool "$1" --cut 1x1+0+0 --printinfo:stats=1 2>/dev/null | grep "Stats Avg" | head -1)
  awk -v r="$2" -v g="$3" -v b="$4" -v a="$5" '{
      d = 0; split(r " " g " " b " " a, want, " ")
      for (i = 1; i <= 4; ++i) { e = $(i + 2) - want[i]; if (e < 0) e = -e; if (e > d) d = e }
      exit d > 1e-4 }' <<<"$stats" && pass || fail "$1: top-left pixel is not $2 $3 $4 $5: $stats"
}
out=$("$glint" render "$unlit" -o d.exr "${small[@]}" 2>&1)
[ $? -eq 0 ] && ! grep -q "has no lights" <<<"$out" && pass || fail "default render: $out"
corner_is d.exr 0.16 0.16 0.16 1
expect 0 "d.exr: 24x16" -- render "$unlit" -o d.exr "${small[@]}" --background 0.5,0.25,0
corner_is d.exr 0.5 0.25 0 1
expect 0 "d.exr: 24x16" -- render "$unlit" -o d.exr "${small[@]}" --env none
corner_is d.exr 0 0 0 1
expect 0 "d.exr: 24x16" -- render "$unlit" -o d.exr "${small[@]}" --env 0.3,0.3,0.3
corner_is d.exr 0.3 0.3 0.3 1  # An explicit environment is its own background.
expect 0 "d.exr: 24x16" -- render "$unlit" -o d.exr "${small[@]}" --background transparent
corner_is d.exr 0 0 0 0
expect 2 "--background: expected env, transparent or R,G,B" -- render "$unlit" -o d.png --background red

# Every kind renders; a map written by oiiotool (not 2:1, to show any size is accepted).
oiiotool --pattern constant:color=0.2,0.4,0.8 8x8 3 -d float -o map.exr >/dev/null 2>&1 ||
  fail "oiiotool could not write map.exr"
for env in none 0.5,0.5,0.5 sky map.exr; do
  expect 0 "e.png: 24x16, 2 spp" -- render "$unlit" -o e.png "${small[@]}" --env "$env"
done

# The background seen by camera rays is the map: a constant map gives its colour (EXR, linear).
expect 0 "bg.exr: 8x8" -- render "$unlit" -o bg.exr --res 8x8 --spp 1 --env map.exr --env-intensity 2
corner=$(oiiotool bg.exr --cut 1x1+0+0 --printinfo:stats=1 2>/dev/null | grep -i "avg" | head -1)
grep -qE "0\.4(0*)? 0\.8(0*)? 1\.6" <<<"$corner" && pass || fail "background pixel: $corner"

# Same bits for any thread count under the sky.
"$glint" render "$lit" -o t1.exr "${small[@]}" --env sky --integrator path --threads 1 -q &&
  "$glint" render "$lit" -o t2.exr "${small[@]}" --env sky --integrator path --threads 2 -q &&
  idiff -a t1.exr t2.exr >/dev/null 2>&1 && pass || fail "sky renders with 1 and 2 threads differ"

finish
