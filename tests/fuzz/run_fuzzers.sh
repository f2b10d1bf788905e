#!/usr/bin/env bash
# make fuzz: runs every libFuzzer target of BUILD for SECONDS each, its corpus
# seeded from the project's shipped files and regression inputs, and reports
# executions and coverage. A crash or hang leaves its input in
# BUILD/fuzz_artifacts/<target>/: copy it into tests/fuzz/regressions/<target>/,
# with its expected outcome in that folder's expected_outcomes.txt (README.md),
# so that ctest replays it from then on.
set -uo pipefail
build=$1
seconds=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

seed() {  # target -> the shipped files that seed it
  case $1 in
    parameter_file) echo "$root/runtime/config/robot.yaml" ;;
    gait_file) echo "$root/runtime/config/gait.yaml" ;;
    plan_file) echo "$root/tests/data/brisk_step_gait.csv" ;;
    problem_file) echo "$root"/runtime/config/optimize*.yaml ;;
    model_file) echo "$root/generator/models/paper_biped.yaml" ;;
    printed_formulas) echo "$root/generator/paper/printed_formulas.yaml $root/tests/data/printed_corrected.yaml" ;;
    mjcf_writer)
      { cat "$root/runtime/config/robot.yaml"; printf '\n---\n'; cat "$root/runtime/config/gait.yaml"; } > "$build/fuzz_corpus/mjcf_writer/shipped.txt" ;;
    cli_vectors) printf 'full_ss\n0.01,0.2,-0.1,0.02,-0.3\n0.3,-0.2,0.5,0.1,0.2\n1,2,3,4,5\n' > "$build/fuzz_corpus/cli_vectors/full_ss.txt" ;;
  esac
}

failed=0
printf '%-18s %12s %8s %8s  %s\n' target executions cov features result
for exe in "$build"/tests/fuzz/fuzz_*; do
  target=$(basename "$exe"); target=${target#fuzz_}
  corpus="$build/fuzz_corpus/$target"; artifacts="$build/fuzz_artifacts/$target/"
  mkdir -p "$corpus" "$artifacts"
  for f in $(seed "$target"); do cp "$f" "$corpus/"; done
  find "$root/tests/fuzz/regressions/$target" -type f ! -name expected_outcomes.txt -exec cp {} "$corpus/" \; 2>/dev/null
  log="$build/fuzz_$target.log"
  "$exe" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 -max_len=8192 -print_final_stats=1 \
         -artifact_prefix="$artifacts" "$corpus" > "$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*')
  if [ $rc -eq 0 ]; then result=ok; else result="FOUND (exit $rc): $(ls "$artifacts" | head -1), log $log"; failed=1; fi
  printf '%-18s %12s %8s %8s  %s\n' "$target" "${runs:-?}" "${cov:-?}" "${ft:-?}" "$result"
done
exit $failed
