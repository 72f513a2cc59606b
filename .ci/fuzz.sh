#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz in the sanitized tree (.ci/sanitized-build.sh,
# build-asan/) and runs each for a bounded time from its seed corpus
# (tests/data/fuzz_corpus/NAME), after replaying its stored regressions
# (tests/data/fuzz_regressions/NAME). A crash, leak, sanitizer report, timeout or
# out-of-memory fails the run; the input that did it is kept in build-asan/artifacts/.
# Usage: bash .ci/fuzz.sh [NAME…]     (default: every target)
# Environment: AMLOC_ASAN_BUILD_DIR (default build-asan), AMLOC_FUZZ_SECONDS (per
# target, default 20), AMLOC_FUZZ_SEED (default 1; 0 picks a random seed), JOBS
# (build jobs and fuzzers run at once, default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${AMLOC_ASAN_BUILD_DIR:-build-asan}
export AMLOC_ASAN_BUILD_DIR=$build_dir
seconds=${AMLOC_FUZZ_SECONDS:-20}
# A fixed seed makes a run reproducible: CI explores the same inputs each time, so
# a new finding comes from a change in the code, not from luck. 0: a random seed.
seed=${AMLOC_FUZZ_SEED:-1}
targets=("$@")
if ((${#targets[@]} == 0)); then
  targets=(map_yaml image wean_map carmen_line wean_line log_file npy belief robot_command)
fi
start=$(date +%s)
# The tree .ci/sanitize.sh tests: after it, this builds nothing new.
bash .ci/sanitized-build.sh $(printf 'fuzz_%s ' "${targets[@]}")
built=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1
# Leaks inside system libraries that keep caches for the process's life (.ci/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
# Replays the regressions of target $1, then fuzzes it; the verdict goes to
# $work/verdict (ok, regression or fuzz) and the log to $work/report.txt.
fuzz_one() {
  local name=$1
  local fuzzer="$build_dir/tests/fuzz/fuzz_$name"
  local work="$build_dir/fuzz_work/$name"
  local artifacts="$build_dir/artifacts/$name/"
  rm -rf "$work" && mkdir -p "$work/corpus" "$work/tmp" "$artifacts"
  # libFuzzer ends a timed run without the exit handlers that remove the targets'
  # scratch folders, so they go under $work rather than into /tmp.
  export TMPDIR="$work/tmp"
  local regressions=(tests/data/fuzz_regressions/"$name"/*)
  {
    if [[ -e "${regressions[0]}" ]]; then
      echo "== $name: replayed ${#regressions[@]} regression input(s)"
      if ! "$fuzzer" -rss_limit_mb=2048 -timeout=10 "${regressions[@]}" >"$work/regressions.txt" 2>&1; then
        tail -40 "$work/regressions.txt"
        echo regression >"$work/verdict"
        return
      fi
    fi
    echo "== $name: fuzzed for ${seconds} s"
    # New inputs go to $work/corpus; the seed corpus in the repository is only read.
    if ! "$fuzzer" -seed="$seed" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
        -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts" "$work/corpus" \
        "tests/data/fuzz_corpus/$name" >"$work/fuzz.txt" 2>&1; then
      tail -60 "$work/fuzz.txt"
      echo fuzz >"$work/verdict"
      return
    fi
    grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$work/fuzz.txt" | tr '\n' ' '
    echo
    echo ok >"$work/verdict"
  } >"$work/report.txt" 2>&1
}

# One target per core at a time: each fuzzer is single-threaded.
parallel=${JOBS:-$(nproc)}
for name in "${targets[@]}"; do
  while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
  fuzz_one "$name" &
done
wait
failed=()
for name in "${targets[@]}"; do
  work="$build_dir/fuzz_work/$name"
  cat "$work/report.txt"
  verdict=$(cat "$work/verdict" 2>/dev/null || echo "no verdict")
  if [[ "$verdict" == regression ]]; then failed+=("$name (regression)"); fi
  if [[ "$verdict" != ok && "$verdict" != regression ]]; then failed+=("$name"); fi
done
done_at=$(date +%s)
echo "fuzz: build $((built - start)) s, fuzzing $((done_at - built)) s"
if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]} (inputs under $build_dir/artifacts/)"
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran clean"
