// The libFuzzer entry point of one target; AMLOC_FUZZ_FUNCTION names it (see
// tests/fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return amloc::fuzz::AMLOC_FUZZ_FUNCTION(data, size);
}
