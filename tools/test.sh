#!/usr/bin/env bash
# Installs what gyrosim needs, builds the release preset and runs the unit and validation tests
# (the `slow` label is left out; run it with: ctest --preset release -L slow).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release
cmake --build --preset release
ctest --preset release -L 'unit|validation'
