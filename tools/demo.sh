#!/usr/bin/env bash
# Installs what gyrosim needs, builds it and runs the main job: the classic takeoff of the demo
# gyroplane (scenarios/classic_takeoff.toml), written to runs/classic_takeoff/ (history.csv,
# summary.json, history.png, frames/*.png at t = 0, 1, 2, 5, 6, 8 s, the resolved scenario and
# aircraft, log.txt). About 2–3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release
cmake --build --preset release
./build/release/gyrosim run scenarios/classic_takeoff.toml --out runs/classic_takeoff --overwrite
