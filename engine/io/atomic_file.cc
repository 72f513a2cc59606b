#include "engine/io/atomic_file.h"

#include <cerrno>
#include <cstring>

namespace amloc {

Status WriteFileAtomically(const std::string& path,
                           const std::function<Status(std::FILE*)>& write) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    return MakeError(path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno));
  }
  Status status = write(f);
  if (status.ok() && (std::fflush(f) != 0 || std::ferror(f) != 0)) {
    status = MakeError(path, 0, "", std::string("write failed: ") + std::strerror(errno));
  }
  if (std::fclose(f) != 0 && status.ok()) {
    status = MakeError(path, 0, "", std::string("close failed: ") + std::strerror(errno));
  }
  if (status.ok() && std::rename(tmp.c_str(), path.c_str()) != 0) {
    status =
        MakeError(path, 0, "", std::string("cannot rename ") + tmp + ": " + std::strerror(errno));
  }
  if (!status.ok()) std::remove(tmp.c_str());
  return status;
}

Status WriteTextFileAtomically(const std::string& path, const std::string& contents) {
  return WriteFileAtomically(path, [&](std::FILE* f) -> Status {
    if (!contents.empty() &&
        std::fwrite(contents.data(), 1, contents.size(), f) != contents.size()) {
      return MakeError(path, 0, "", "short write");
    }
    return Status();
  });
}

}  // namespace amloc
