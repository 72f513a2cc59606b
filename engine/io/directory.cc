#include "engine/io/directory.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace amloc {

Status MakeDirectory(const std::string& dir, const std::string& field) {
  if (::mkdir(dir.c_str(), 0755) == 0 || errno == EEXIST) return {};
  return MakeError(dir, 0, field, std::string("cannot create: ") + std::strerror(errno));
}

}  // namespace amloc
