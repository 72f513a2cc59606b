// The CPU filter backends under test, by name.
#ifndef AMLOC_TESTS_SUPPORT_BACKENDS_H_
#define AMLOC_TESTS_SUPPORT_BACKENDS_H_

#include <cstdint>
#include <memory>
#include <string>

#include "engine/common/aligned_buffer.h"
#include "engine/backend/filter_backend.h"
#include "engine/sensor/range_table.h"

namespace amloc::test {

// Returns the backends under test by name: "reference", "cpu1", "cpu2" (threads).
std::unique_ptr<ComputeBackend> MakeBackend(const std::string& name,
                                           std::shared_ptr<const RangeTableSet> tables,
                                           const AlignedBuffer<std::uint8_t>& mask);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_BACKENDS_H_
