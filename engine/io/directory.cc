#include "engine/io/directory.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace amloc {

Status EnsureDirectory(const std::string& dir, const std::string& field) {
  if (dir.empty()) return WithCode(MakeError("", 0, field, "no output directory"), ErrorCode::kIo);
  if (::mkdir(dir.c_str(), 0755) == 0 || errno == EEXIST) return Status();
  return WithCode(
      MakeError(dir, 0, field, std::string("cannot create directory: ") + std::strerror(errno)),
      ErrorCode::kIo);
}

}  // namespace amloc
