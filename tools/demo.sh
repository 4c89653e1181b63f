#!/usr/bin/env bash
# Installs what gyrosim needs, builds it and runs the main job. Until the takeoff scenario exists
# (issue 5) the main job is a flow demo: the Schäfer–Turek 2D-1 cylinder, written to runs/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/gyrosim run scenarios/validation/cylinder.toml --out runs/demo --overwrite
