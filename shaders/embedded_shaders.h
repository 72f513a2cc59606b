// The filter's compute shaders as SPIR-V embedded in the binary (compiled from
// shaders/*.comp by glslangValidator at build time; see shaders/CMakeLists.txt).
#ifndef AMLOC_SHADERS_EMBEDDED_SHADERS_H_
#define AMLOC_SHADERS_EMBEDDED_SHADERS_H_

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace amloc::shaders {

// One compiled shader variant, e.g. "motion_theta_f64".
struct SpirvBlob {
  const char* name;
  const std::uint32_t* words;
  std::size_t word_count;
};

// Returns every embedded shader variant.
const std::vector<SpirvBlob>& AllSpirv();

// Returns the variant named `name`, or nullptr when there is none.
const SpirvBlob* FindSpirv(std::string_view name);

}  // namespace amloc::shaders

#endif  // AMLOC_SHADERS_EMBEDDED_SHADERS_H_
