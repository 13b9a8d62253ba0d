#!/usr/bin/env bash
# Faults while running. SIGINT / SIGTERM during a render: glint stops promptly, exits
# 128 + signal, and writes the tiles done so far only with --save-partial. A render too large for
# memory is refused up front. A failed write (the disk full) leaves no partial file and keeps the
# previous image.
# Usage: faults_test.sh GLINT SOURCE_DIR WORK_DIR
set -uo pipefail
source "$(dirname "$0")/cli_helpers.sh" "$@"
check() { if eval "$1"; then passed=$((passed + 1)); else echo "FAIL: $2"; failed=$((failed + 1)); fi; }

# A render long enough to interrupt (seconds at this spp), signalled once it has started.
slow=("$src/scenes/default.gltf" --res 640x360 --spp 4096 -q)
for sig in INT TERM; do
  for partial in no yes; do
    out="$sig-$partial.png"
    extra=()
    [ $partial = yes ] && extra=(--save-partial)
    "$glint" render "${slow[@]}" -o "$out" "${extra[@]}" 2>"$out.err" &
    pid=$!
    sleep 1.5
    start=$(date +%s%N)
    kill -$sig $pid
    wait $pid
    rc=$?
    ms=$((($(date +%s%N) - start) / 1000000))
    code=$([ $sig = INT ] && echo 130 || echo 143)
    check "[ $rc -eq $code ]" "SIG$sig ($partial): exit $rc, expected $code"
    check "[ $ms -lt 3000 ]" "SIG$sig ($partial): took $ms ms to stop"
    check "grep -q 'interrupted by SIG$sig' $out.err" "SIG$sig ($partial): message: $(cat $out.err)"
    if [ $partial = yes ]; then
      check "[ -s $out ]" "SIG$sig: --save-partial wrote no image"
    else
      check "[ ! -e $out ]" "SIG$sig: an image was written without --save-partial"
    fi
  done
done
check "[ -z \"\$(ls -A | grep tmp)\" ]" "temporary files left: $(ls -A)"

# Absurd sizes are refused up front with a clear message, not killed by the kernel.
msg=$("$glint" render "$src/scenes/default.gltf" -o big.png --res 32768x32768 2>&1)
check "[ $? -eq 1 ]" "huge render did not exit 1"
check "grep -qE 'needs about [0-9.]+ GiB but only' <<<\"\$msg\"" "huge render message: $msg"
check "[ ! -e big.png ]" "huge render wrote an image"

# Disk full, simulated with a file-size limit (SIGXFSZ ignored, so write() fails with EFBIG).
echo previous > full.exr
msg=$(trap '' XFSZ; ulimit -f 8; "$glint" render "$src/scenes/default.gltf" -o full.exr --res 256x256 --spp 1 -q 2>&1)
check "[ $? -eq 1 ]" "failed write did not exit 1"
check "grep -q 'full.exr: cannot write image' <<<\"\$msg\"" "failed write message: $msg"
check "[ \"\$(cat full.exr)\" = previous ]" "failed write clobbered the previous file"
check "[ -z \"\$(ls -A | grep tmp)\" ]" "failed write left a temporary: $(ls -A)"

finish
