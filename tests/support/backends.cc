#include "tests/support/backends.h"

#include <catch2/catch.hpp>
#include <utility>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"

namespace amloc::test {

std::unique_ptr<ComputeBackend> MakeBackend(const std::string& name,
                                           std::shared_ptr<const RangeTableSet> tables,
                                           const AlignedBuffer<std::uint8_t>& mask) {
  if (name == "reference") return std::make_unique<ReferenceBackend>(std::move(tables), mask);
  if (name == "cpu1") return std::make_unique<CpuBackend>(std::move(tables), mask, 1);
  if (name == "cpu2") return std::make_unique<CpuBackend>(std::move(tables), mask, 2);
  FAIL("no backend " << name);
  return nullptr;
}

}  // namespace amloc::test
