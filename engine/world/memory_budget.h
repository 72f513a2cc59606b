// Up-front memory checks: a grid that would not fit is refused before anything
// is allocated, with the figure it needs and a coarser grid that would fit.
#ifndef AMLOC_ENGINE_WORLD_MEMORY_BUDGET_H_
#define AMLOC_ENGINE_WORLD_MEMORY_BUDGET_H_

#include <cstdint>
#include <string>

#include "engine/common/status.h"
#include "engine/grid/grid_geometry.h"

namespace amloc {

// Returns `bytes` as "1.23 GiB", as memory refusals print it.
std::string Gib(std::uint64_t bytes);

// Returns the bytes the filter needs on `geometry` with `tables` range tables of
// `bytes_per_bin` bytes: the belief, its scratch twin and the tables.
std::uint64_t FilterMemoryBytes(const GridGeometry& geometry, int tables, int bytes_per_bin);

// Returns half of the machine's physical memory, the default limit.
std::uint64_t DefaultMemoryLimit();

// Returns OK when `needed` ≤ `limit`, else an error stating both and the xy
// resolution and angle count (each changed alone) that would fit.
Status CheckMemory(const GridGeometry& geometry, std::uint64_t needed, std::uint64_t limit);

// Returns the peak resident set size of this process in bytes (0 when unknown).
std::uint64_t PeakResidentBytes();

// Restarts the kernel's count of the peak resident set (Linux), so that
// PeakResidentSinceReset measures one run of several in a process.
void ResetPeakResident();

// Returns the peak resident set (VmHWM) since the last reset in bytes (0 when unknown).
std::uint64_t PeakResidentSinceReset();

}  // namespace amloc

#endif  // AMLOC_ENGINE_WORLD_MEMORY_BUDGET_H_
