#!/usr/bin/env bash
# glint check --shard I/N and --collect: three shards, collected, give the verdicts, metrics and
# JUnit cases of one unsharded run, also after the shard folders moved (CI artifacts); missing,
# repeated and foreign shards, bad shard specs and folders that hold no results are refused by
# name. Small renders of the bundled scenes, with one failing case so that verdicts differ.
# Usage: check_shard_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
# shellcheck source=../app/cli_helpers.sh
source "$(dirname "$0")/../app/cli_helpers.sh" "$@"
scenes=$src/scenes

mkdir goldens
for s in default textured cornell_box; do
  "$glint" render "$scenes/$s.gltf" -o "goldens/$s.png" --res 32x18 --spp 2 --quiet
done
"$glint" render "$scenes/default.gltf" -o goldens/default_big.png --res 64x36 --spp 2 --quiet
# manifest FILE CASE...: the cases (by letter, in the order given) as a manifest.
manifest() {
  local file=$1 sep="" c
  shift
  {
    echo '{"defaults": {"settings": {"res": "32x18", "spp": 2}}, "cases": ['
    for c in "$@"; do
      case $c in
        a) line='"name": "a_default", "scene": "'$scenes'/default.gltf", "golden": "goldens/default.png"' ;;
        b) line='"name": "b_textured", "scene": "'$scenes'/textured.gltf", "golden": "goldens/textured.png"' ;;
        c) line='"name": "c_wrong", "scene": "'$scenes'/textured.gltf", "golden": "goldens/default.png"' ;;
        d) line='"name": "d_big", "scene": "'$scenes'/default.gltf", "golden": "goldens/default_big.png", "settings": {"res": "64x36"}' ;;
        e) line='"name": "e_cornell", "scene": "'$scenes'/cornell_box.gltf", "golden": "goldens/cornell_box.png"' ;;
      esac
      echo "$sep{$line}"
      sep=,
    done
    echo ']}'
  } >"$file"
}
manifest m.json a b c d e
manifest reordered.json e d c b a  # The same cases in another order.
manifest fewer.json a b c d

expect 1 '^1 failed, ' -- check m.json --out full --junit full.junit.xml
full=$out
for i in 0 1 2; do
  "$glint" check m.json --shard "$i/3" --out "shard$i" >"shard$i.txt" 2>&1
  [ -f "shard$i/glint-shard.json" ] && pass || fail "shard $i wrote no results: $(cat "shard$i.txt")"
done
# Every case ran in exactly one shard.
ran=$(cat shard?.txt | grep -oE '^(PASS|WARN|FAIL) [a-z_]+' | awk '{print $2}' | sort | tr '\n' ' ')
[ "$ran" = "a_default b_textured c_wrong d_big e_cornell " ] && pass || fail "cases run by the shards: $ran"
# The split depends on the cases, not their order in the manifest.
for i in 0 1 2; do
  "$glint" check reordered.json --shard "$i/3" --out "reordered$i" >"reordered$i.txt" 2>&1
  diff <(grep -oE '^(PASS|WARN|FAIL) [a-z_]+' "shard$i.txt" | sort) \
       <(grep -oE '^(PASS|WARN|FAIL) [a-z_]+' "reordered$i.txt" | sort) >/dev/null && pass ||
    fail "shard $i holds other cases when the manifest is reordered"
done

# Collected from moved folders, it is the unsharded run: lines, counts, exit code, JUnit.
mkdir artifacts && mv shard0 shard1 shard2 artifacts/
expect 1 '^1 failed, ' -- check --collect artifacts/shard2 artifacts/shard0 artifacts/shard1 \
  --junit collected.junit.xml --report report/index.html
diff <(grep -E '^(PASS|WARN|FAIL) ' <<<"$full") <(grep -E '^(PASS|WARN|FAIL) ' <<<"$out") >/dev/null &&
  pass || fail "collected lines differ from the unsharded run's: $out"
grep -q '^1 failed, 0 warned, 4 passed of 5$' <<<"$out" && pass || fail "collected counts: $out"
diff <(sed 's/ time="[^"]*"//g' full.junit.xml) <(sed 's/ time="[^"]*"//g' collected.junit.xml) >/dev/null &&
  pass || fail "collected JUnit differs from the unsharded run's"
[ -f report/index.html ] && grep -q c_wrong report/index.html && pass || fail "no collected HTML report"
# The report's images came from the moved folders.
[ "$(ls report/index_images 2>/dev/null | wc -l)" -gt 0 ] && pass || fail "the report has no images"

# What cannot be collected, by name.
expect 2 'shard 1/3 of .*m.json missing$' -- check --collect artifacts/shard0 artifacts/shard2
expect 2 'shards 0/3, 2/3 of .*m.json missing$' -- check --collect artifacts/shard1
expect 2 'artifacts/shard0: shard 0/3 was given twice' -- check --collect artifacts/shard0 artifacts/shard0 artifacts/shard1 artifacts/shard2
"$glint" check fewer.json --shard 1/3 --out fewer1 >/dev/null 2>&1
expect 2 'fewer1: shard 1/3 of .*fewer.json does not belong with artifacts/shard0' -- check --collect artifacts/shard0 fewer1 artifacts/shard2
expect 2 'goldens: not a shard.s results \(no glint-shard.json\)$' -- check --collect goldens
echo '{"format": "glint check shard 1"}' >artifacts/shard1/glint-shard.json
expect 2 'shard1/glint-shard.json: malformed shard results' -- check --collect artifacts/shard0 artifacts/shard1 artifacts/shard2

# Bad shard specs and combinations are usage errors.
for spec in 3/2 0/0 a/b 1/ -1/2; do
  expect 2 'shard' -- check m.json --shard "$spec" --out x
done
expect 2 '^glint: error: --shard 0/2: needs --out' -- check m.json --shard 0/2
expect 2 'excludes|Excludes' -- check m.json --collect artifacts/shard0
expect 2 'manifest' -- check
finish
