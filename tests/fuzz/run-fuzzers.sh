#!/usr/bin/env bash
# Runs VariPlan's libFuzzer targets (docs/reliability.md, fuzzing).
#   tests/fuzz/run-fuzzers.sh [SECONDS] [TARGET ...]
# SECONDS per target (default 600, run one after the other); TARGETs default to all eight:
# scenario-json planning-scenario-json hexapod-scenario-json project-json path-csv joint-csv command-line
# legal-options (random legal projects, planned: bytes are choices, see tests/fuzz/LegalOptionsTarget.cpp).
# Builds the "fuzz" preset (clang, ASan + UBSan, libFuzzer) when needed. Each target's corpus grows
# in build-fuzz/corpus/<target>, seeded by variplan-fuzz-seeds (the project's own writers: every
# built-in, a project per robot, a small solve's joints CSV), resources/scenarios, tests/data/bad and
# tests/data/fuzz; a finding is written to build-fuzz/findings/<target>/:
# fix it, then keep the input as tests/data/fuzz/<target>/<what-it-broke> (test_fuzz_regressions
# replays it in every build). The last lines per target (executions, coverage, findings) go to
# build-fuzz/fuzz-summary-<target>.txt. Two runs with different targets may go side by side (one core each).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
seconds=${1:-600}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scenario-json planning-scenario-json hexapod-scenario-json project-json path-csv joint-csv command-line legal-options)

cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
build="$root/build-fuzz"
seeds=$(mktemp -d)
trap 'rm -rf "$seeds"' EXIT
"$build/tests/fuzz/variplan-fuzz-seeds" "$seeds"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:suppressions=$root/tests/sanitizers/asan.supp"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp "$seeds/$t/"* "$corpus/"
  if [ -d "tests/data/fuzz/$t" ]; then cp "tests/data/fuzz/$t/"* "$corpus/" 2>/dev/null || true; fi
  case "$t" in
    *-json) cp resources/scenarios/*.json tests/data/bad/*.json "$corpus/" ;;
    *-csv) cp tests/data/bad/*.csv "$corpus/" ;;
    command-line)  # the bad-input corpus's argument lists, one argument per line
      n=0
      grep -v '^#' tests/data/bad/cases.txt | grep -v '^$' | cut -f3 | while IFS= read -r args; do
        n=$((n + 1)); printf '%s' "$args" | tr ' ' '\n' > "$corpus/case-$n.txt"; done ;;
  esac
  dict=()
  [ "$t" = command-line ] && dict=(-dict="$root/tests/fuzz/command-line.dict")
  log="$build/fuzz-$t.log"
  echo "== fuzz_$t for $seconds s (corpus $corpus, log $log)"
  # From the bad-input folder: the command lines name its files relative to it (read only).
  if (cd tests/data/bad && "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
        -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" "$corpus") > "$log" 2>&1; then
    result="no finding"
  else
    result="FINDING (see $log and $findings)"
    status=1
  fi
  {
    echo "fuzz_$t: $result"
    grep -E '^#[0-9]+.*(DONE|cov:)' "$log" | tail -1
    grep -E 'stat::number_of_executed_units|stat::peak_rss_mb' "$log"
    echo "corpus files: $(ls "$corpus" | wc -l)"
  } | tee "$build/fuzz-summary-$t.txt"
done
exit $status
