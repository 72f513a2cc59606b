// Compressed NumPy archives (.npz): a zip of members deflated, which
// numpy.load opens as a dict — .npy members as arrays, any other as bytes.
#ifndef AMLOC_ENGINE_IO_NPZ_H_
#define AMLOC_ENGINE_IO_NPZ_H_

#include <string>
#include <vector>

#include "engine/common/status.h"

namespace amloc {

// One member: its name in the archive ("belief.npy", "metadata.json") and bytes.
struct NpzMember {
  std::string name;
  std::string bytes;
};

// Writes `members`, deflated, to `path`, replacing it atomically (libzip writes
// a temporary file and renames it); errors name the file.
Status WriteNpz(const std::string& path, const std::vector<NpzMember>& members);

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_NPZ_H_
