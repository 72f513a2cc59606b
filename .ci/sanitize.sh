#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer + UndefinedBehaviorSanitizer
# (.ci/sanitized-build.sh: clang -O1, assertions on, Vulkan and benchmarks off) in
# build-asan/ and runs it; any sanitizer report fails the run. Usage, from anywhere:
#   bash .ci/sanitize.sh            # the whole suite
#   AMLOC_SANITIZE_TESTS='^(map|log)_test' bash .ci/sanitize.sh   # a ctest -R subset
#   AMLOC_SANITIZE_TARGETS='amloc map_test log_test' AMLOC_SANITIZE_TESTS='^(map_test|log_test|cli: )' \
#     bash .ci/sanitize.sh          # build only these targets (then -R must match them)
# Environment: AMLOC_ASAN_BUILD_DIR (default build-asan), JOBS (default nproc),
# AMLOC_SANITIZE_EXCLUDE (a ctest -E regex).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${AMLOC_ASAN_BUILD_DIR:-build-asan}
export AMLOC_ASAN_BUILD_DIR=$build_dir
jobs=${JOBS:-$(nproc)}
start=$(date +%s)
# shellcheck disable=SC2086  # a list of target names
bash .ci/sanitized-build.sh ${AMLOC_SANITIZE_TARGETS:-}
built=$(date +%s)
# Any report aborts the process (so the test fails) and prints its stack.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
# Leaks inside system libraries that keep caches for the process's life (.ci/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
ctest_args=(--test-dir "$build_dir" --output-on-failure -j"$jobs" --timeout 300)
if [[ -n "${AMLOC_SANITIZE_TESTS:-}" ]]; then ctest_args+=(-R "$AMLOC_SANITIZE_TESTS"); fi
if [[ -n "${AMLOC_SANITIZE_EXCLUDE:-}" ]]; then ctest_args+=(-E "$AMLOC_SANITIZE_EXCLUDE"); fi
ctest "${ctest_args[@]}"
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((done_at - built)) s"
