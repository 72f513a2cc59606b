#include "shaders/embedded_shaders.h"

namespace amloc::shaders {

const SpirvBlob* FindSpirv(std::string_view name) {
  for (const SpirvBlob& blob : AllSpirv()) {
    if (name == blob.name) return &blob;
  }
  return nullptr;
}

}  // namespace amloc::shaders
