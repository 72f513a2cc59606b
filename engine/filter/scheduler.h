// The scheduling layer: decides which backend runs the filter's operations and
// with how many threads. Callers ask for a kind; what ran is reported back.
#ifndef AMLOC_ENGINE_FILTER_SCHEDULER_H_
#define AMLOC_ENGINE_FILTER_SCHEDULER_H_

#include <memory>
#include <string>

#include "engine/common/status.h"
#include "engine/filter/filter_backend.h"
#include "engine/sensor/range_table.h"

namespace amloc {

enum class BackendKind { kAuto, kCpu, kVulkan };

// Returns the kind named "auto", "cpu" or "vulkan", or an error naming the field.
Result<BackendKind> ParseBackendKind(const std::string& name);

struct BackendRequest {
  BackendKind kind = BackendKind::kAuto;
  int threads = 0;  // 0 = all cores
};

struct BackendChoice {
  std::unique_ptr<FilterBackend> backend;
  std::string name;     // what runs, e.g. "cpu AVX3 x2 threads"
  std::string warning;  // set when the request could not be met as asked
};

// Returns the backend for `request` over `tables` and `free_mask`. A Vulkan request
// in a build or on a machine without Vulkan falls back to the CPU with a warning.
BackendChoice CreateBackend(const BackendRequest& request,
                            std::shared_ptr<const RangeTableSet> tables,
                            const AlignedBuffer<std::uint8_t>& free_mask);

}  // namespace amloc

#endif  // AMLOC_ENGINE_FILTER_SCHEDULER_H_
