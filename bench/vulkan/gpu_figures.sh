#!/usr/bin/env bash
# The GPU figures in one shot, for a machine with an NVIDIA GPU: builds Release with
# the benchmarks, then runs amloc_vulkan_bench (every shader and operation, GPU
# timestamps) and, beside it, amloc_bench's CPU backend and scalar reference for
# the same operations; writes both JSON files and the device's description.
#
#   bench/vulkan/gpu_figures.sh [OUT_DIR]   (default: $OUT if set, else ./gpu_figures)
#
# Environment: BUILD_DIR (default /tmp/amloc-gpu-build), JOBS (default nproc),
# REPETITIONS (default 3), CPU_FILTER (the amloc_bench regex; default the filter
# and expected-entropy operations).
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-${OUT:-$PWD/gpu_figures}}"
build="${BUILD_DIR:-/tmp/amloc-gpu-build}"
jobs="${JOBS:-$(nproc)}"
reps="${REPETITIONS:-3}"
cpu_filter="${CPU_FILTER:-BM_(MotionUpdate|SensorUpdate|Normalize|Entropy|ExpectedEntropyExact)}"
mkdir -p "$out"

{
  date -u +%FT%TZ
  git rev-parse HEAD 2>/dev/null || echo "(no git)"
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1 || true
  vulkaninfo --summary 2>&1 | grep -E "deviceName|deviceType|driverName" || true
  lscpu | grep -E "Model name|^CPU\(s\)" || true
} | tee "$out/machine.txt"

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DAMLOC_WITH_VULKAN=ON \
  -DAMLOC_BUILD_BENCH=ON -DAMLOC_BUILD_TESTS=OFF >"$out/configure.log"
cmake --build "$build" -j"$jobs" --target amloc_vulkan_bench amloc_bench >"$out/build.log"

# Vulkan: GPU timestamps (manual time); the device is named in the JSON context.
"$build/bench/vulkan/amloc_vulkan_bench" --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/vulkan.json" \
  --benchmark_out_format=json | tee "$out/vulkan.txt"
# CPU: the fast backend on all cores and the scalar reference, same grids.
"$build/bench/amloc_bench" --benchmark_filter="$cpu_filter" --benchmark_repetitions="$reps" \
  --benchmark_report_aggregates_only=true --benchmark_out="$out/cpu.json" \
  --benchmark_out_format=json | tee "$out/cpu.txt"
echo "wrote $out/{machine.txt,vulkan.json,cpu.json}"
