#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS] [RUNS] — builds the libFuzzer targets (preset `fuzz`: clang 14, everything
# instrumented, ASan + UBSan, leaks checked) and fuzzes each reader for RUNS executions (default 10^6)
# or SECONDS (default 600), whichever comes first, starting from tests/fuzz/corpus/<target>. The
# corpus grows in build/fuzz/corpus_<target>; findings (crash-*, leak-*, timeout-*) land in
# build/fuzz/findings_<target>/ — add them to tests/fuzz/corpus/<target>/ once fixed, so the replay
# test keeps them. Exits 1 when a target found something.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-600}
runs=${2:-1000000}
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target fuzz_scenario fuzz_stl fuzz_airfoil
status=0
for t in scenario stl airfoil; do
  work=build/fuzz/corpus_$t findings=build/fuzz/findings_$t
  mkdir -p "$work" "$findings"
  cp tests/fuzz/corpus/$t/* "$work/"
  echo "== fuzz_$t: $runs runs or $secs s"
  if ! build/fuzz/tests/fuzz_$t "$work" -runs="$runs" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" > "build/fuzz/fuzz_$t.log" 2>&1; then
    status=1
    echo "   FINDING: see build/fuzz/fuzz_$t.log and $findings/"
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|Done [0-9]+ runs" "build/fuzz/fuzz_$t.log" || true
done
exit $status
