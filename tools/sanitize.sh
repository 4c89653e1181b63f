#!/usr/bin/env bash
# The sanitizer build's unit tests: preset debug (GCC, ASan + UBSan, the libraries at -O1, the
# scenario layer and the tests at -O0, GYRO_FEW_KERNELS). Not part of CI's default run (.ci/run: it
# took 712 s there, with three tests left out); `GYRO_CI_SANITIZE=1 .ci/run` adds it. Arguments go to
# ctest, e.g. `tools/sanitize.sh -R 'Restart|Checkpoint'` for the tests of one change.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset debug
cmake --build --preset debug --target unit_tests
ctest --preset debug -L unit "$@"
