#include "tests/support/temp_dir.h"

#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <system_error>

#include "tests/support/files.h"

namespace amloc::test {

TempDir::TempDir(const std::string& prefix) {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  REQUIRE(std::filesystem::create_directories(path_));
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::File(const std::string& name) const { return (path_ / name).string(); }

std::string TempDir::Write(const std::string& name, const std::string& bytes) const {
  const std::string file = File(name);
  WriteBytes(file, bytes);
  return file;
}

}  // namespace amloc::test
