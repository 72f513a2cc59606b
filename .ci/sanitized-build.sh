#!/usr/bin/env bash
# Configures and builds the sanitized tree that .ci/sanitize.sh tests and
# .ci/fuzz.sh fuzzes: clang, -O1, AddressSanitizer + UndefinedBehaviorSanitizer
# with -fno-sanitize-recover=all, and libFuzzer's coverage instrumentation
# (fuzzer-no-link) so the fuzz targets and the test suite share one build.
# Vulkan, benchmarks and the Python module (whose interpreter is not
# instrumented) are off. Usage: bash .ci/sanitized-build.sh [TARGET…]
# (default: everything). Environment: AMLOC_ASAN_BUILD_DIR (default build-asan),
# JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
# libFuzzer and the sanitizer runtimes come with clang's runtime package.
bash .ci/install-deps.sh clang libclang-rt-14-dev
build_dir=${AMLOC_ASAN_BUILD_DIR:-build-asan}
jobs=${JOBS:-$(nproc)}
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="-O1 -gline-tables-only $san" -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only $san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DAMLOC_WITH_VULKAN=OFF -DAMLOC_BUILD_BENCH=OFF -DAMLOC_BUILD_PYTHON=OFF \
  -DAMLOC_BUILD_FUZZERS=ON >/dev/null
if (($#)); then
  cmake --build "$build_dir" -j"$jobs" --target "$@"
else
  cmake --build "$build_dir" -j"$jobs"
fi
