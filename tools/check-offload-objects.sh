#!/usr/bin/env bash
# tools/check-offload-objects.sh BUILD_DIR — in a clang offload build (preset offload-host), fails if
# an object file holds an OpenMP target region that was compiled for the host alone.
#
# Under clang only the files named by gyro_offload_sources() get -fopenmp-targets (cmake/GyroOptions.cmake).
# A target region in any other file is still compiled, as host code, and runs on the host with the
# device's pointers: the tests would pass without testing the offload. Such a region calls
# __kmpc_fork_teams (the host's `teams`, which the project uses only under `target`) and has no
# .omp_offloading.entry symbol, which every region compiled for a device has.
set -euo pipefail
dir=${1:?usage: tools/check-offload-objects.sh BUILD_DIR}
bad=0 objects=0 offload=0
while IFS= read -r -d '' o; do
  objects=$((objects + 1))
  syms=$(nm "$o" 2>/dev/null || true)
  if grep -q '\.omp_offloading\.entry\.__omp_offloading_' <<<"$syms"; then
    offload=$((offload + 1))
  elif grep -q ' U __kmpc_fork_teams$' <<<"$syms"; then
    echo "error: $o has a target region compiled for the host only; name its source in gyro_offload_sources()"
    bad=1
  fi
done < <(find "$dir" -name '*.o' -print0)
(( objects > 0 )) || { echo "error: no object files under $dir"; exit 1; }
(( offload > 0 )) || { echo "error: no object under $dir was compiled with target regions for a device"; exit 1; }
(( bad == 0 )) || exit 1
echo "offload objects: ${offload} of ${objects} object files hold device code; none has a host-only target region"
