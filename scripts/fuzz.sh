#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (docs/SAFETY.md "Fuzzing"): builds them with clang, ASan and UBSan
# into build-fuzz/, then fuzzes each for SECONDS (default 60), starting from its seed corpus
# fuzz/corpus/<target>. New inputs go to build-fuzz/corpus/<target>, crashes to build-fuzz/crashes/.
# Prints, per target, the executions and the coverage reached; build-fuzz/fuzz-report.csv keeps them.
# A crash found: add its file to fuzz/corpus/<target>, fix the parser, and CI's replay keeps it fixed.
# Usage: scripts/fuzz.sh [TARGET|all] [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
./scripts/install-deps.sh
export CC=clang-14 CXX=clang++-14
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREACHSTIM_FUZZ=ON \
  -DREACHSTIM_BUILD_TESTS=OFF >/dev/null
if [ "$target" = all ]; then
  targets=$(ls fuzz/fuzz_*.cpp | sed 's|fuzz/fuzz_\(.*\)\.cpp|\1|')
else
  targets=$target
fi
cmake --build build-fuzz -j "$(nproc)" --target $(for t in $targets; do echo "fuzz_$t"; done)
echo "target,seconds,executions,exec_per_s,coverage_edges,features,corpus_inputs,crashes" >build-fuzz/fuzz-report.csv
status=0
for t in $targets; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  log="build-fuzz/fuzz_$t.log"
  set +e
  "build-fuzz/bin/fuzz_$t" "build-fuzz/corpus/$t" "fuzz/corpus/$t" -max_total_time="$seconds" \
    -artifact_prefix="build-fuzz/crashes/$t/" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -oP 'stat::number_of_executed_units:\s*\K[0-9]+' "$log" || echo 0)
  speed=$(grep -oP 'stat::average_exec_per_sec:\s*\K[0-9]+' "$log" || echo 0)
  cov=$(grep -oP '#[0-9]+\s+DONE\s+cov: \K[0-9]+' "$log" || grep -oP 'cov: \K[0-9]+' "$log" | tail -1 || echo 0)
  ft=$(grep -oP '#[0-9]+\s+DONE\s+cov: [0-9]+ ft: \K[0-9]+' "$log" || echo 0)
  inputs=$(ls "build-fuzz/corpus/$t" | wc -l)
  crashes=$(ls "build-fuzz/crashes/$t" | wc -l)
  echo "$t,$seconds,$execs,$speed,$cov,$ft,$inputs,$crashes" >>build-fuzz/fuzz-report.csv
  printf '%-18s %8s execs (%s/s), cov %s, ft %s, corpus %s, crashes %s\n' "$t" "$execs" "$speed" "$cov" "$ft" \
    "$inputs" "$crashes"
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    echo "  crash: see $log and build-fuzz/crashes/$t/" >&2
    status=1
  fi
done
exit $status
