#!/usr/bin/env bash
# scripts/cluster/'s Kubernetes files against the Kubernetes API schema, with a real validator
# (kubernetes-validate, from PyPI, which scripts/install-deps puts in .tools/venv), strictly:
# an unknown field is an error. A copy with a misspelled field must fail, so a validator that
# checked nothing could not pass. No cluster is run (none is mocked either). Skipped (exit 77)
# when the validator could not be installed.
# Usage: k8s_validate_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
# shellcheck source=../app/cli_helpers.sh
source "$(dirname "$0")/../app/cli_helpers.sh" "$@"

validate=$(command -v kubernetes-validate || echo "$src/.tools/venv/bin/kubernetes-validate")
if [ ! -x "$validate" ]; then
  echo "SKIP: kubernetes-validate is not installed (scripts/install-deps installs it from PyPI)"
  exit 77
fi
files=("$src"/scripts/cluster/k8s-*.yaml)
[ ${#files[@]} -eq 2 ] && pass || fail "expected 2 Kubernetes files, found ${#files[@]}"
for f in "${files[@]}"; do
  out=$("$validate" --strict "$f" 2>&1) && pass || fail "$(basename "$f") does not validate: $out"
done
# The render Job is an Indexed Job whose pods each render one tile.
grep -q 'completionMode: Indexed' "$src/scripts/cluster/k8s-render-job.yaml" && pass ||
  fail "k8s-render-job.yaml is not an Indexed Job"
grep -q 'JOB_COMPLETION_INDEX' "$src/scripts/cluster/k8s-render-job.yaml" && pass ||
  fail "k8s-render-job.yaml does not pass the completion index to --tile"
sed 's/^\(  *\)parallelism:/\1parallelismm:/' "$src/scripts/cluster/k8s-render-job.yaml" >broken.yaml
cmp -s broken.yaml "$src/scripts/cluster/k8s-render-job.yaml" && fail "the broken copy is not broken"
out=$("$validate" --strict broken.yaml 2>&1) && fail "a misspelled field validated: $out" ||
  { grep -q "parallelismm" <<<"$out" && pass || fail "the validator's error does not name the field: $out"; }
finish
