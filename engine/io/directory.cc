#include "engine/io/directory.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace amloc {
namespace fs = std::filesystem;

Status EnsureDirectory(const std::string& dir, const std::string& field) {
  if (dir.empty()) return WithCode(MakeError("", 0, field, "no output directory"), ErrorCode::kIo);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) {
    return WithCode(MakeError(dir, 0, field, "cannot create directory: " + error.message()),
                    ErrorCode::kIo);
  }
  if (!fs::is_directory(dir, error)) {
    return WithCode(MakeError(dir, 0, field, "exists and is not a directory"), ErrorCode::kIo);
  }
  return Status();
}

Status CheckWritable(const std::string& path, const std::string& field) {
  if (path.empty()) return Status();
  std::error_code error;
  if (fs::is_directory(path, error)) {
    return WithCode(MakeError(path, 0, field, "is a directory, not a file"), ErrorCode::kIo);
  }
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (!fs::is_directory(folder, error)) {
    return WithCode(MakeError(path, 0, field, "its folder " + folder + " does not exist"),
                    ErrorCode::kIo);
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    return WithCode(MakeError(path, 0, field, "its folder " + folder + " is not writable"),
                    ErrorCode::kIo);
  }
  return Status();
}

Status CheckAllWritable(std::initializer_list<OutputPath> outputs) {
  for (const OutputPath& output : outputs) {
    Status writable = CheckWritable(output.path, output.field);
    if (!writable.ok()) return writable;
  }
  return Status();
}

}  // namespace amloc
