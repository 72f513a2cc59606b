// A fresh temporary folder for one test, removed with its contents at the end.
#ifndef AMLOC_TESTS_SUPPORT_TEMP_DIR_H_
#define AMLOC_TESTS_SUPPORT_TEMP_DIR_H_

#include <filesystem>
#include <string>

namespace amloc::test {

// A new empty folder under the system's temporary folder, named `prefix`, the
// process id and a counter; it is removed with its contents on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "amloc_test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Returns the folder's path.
  std::string path() const { return path_.string(); }
  // Returns the path of `name` inside the folder.
  std::string File(const std::string& name) const;
  // Writes `bytes` as they are to `name` inside the folder and returns its path.
  std::string Write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path path_;
};

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_TEMP_DIR_H_
