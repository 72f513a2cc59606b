// Tables of malformed files that a reader must refuse, and the check that each
// error names the file and says what is wrong where.
#ifndef AMLOC_TESTS_SUPPORT_REFUSALS_H_
#define AMLOC_TESTS_SUPPORT_REFUSALS_H_

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "tests/support/temp_dir.h"

namespace amloc::test {

// A file that a reader must refuse, and what its error must say: the line (0 for
// none, kAnyLine for any line, kLineUnchecked when not checked), the field and a
// part of the message.
struct BadFile {
  const char* name;
  std::string bytes;
  int line;
  const char* field;
  const char* message_part;
};
inline constexpr int kAnyLine = -1;        // BadFile::line: any line > 0
inline constexpr int kLineUnchecked = -2;  // BadFile::line: not checked

// Writes each of `cases` to `file_name` in `dir`, reads it with `read` (a path to
// a Result) and checks that the error names that path and says what the case says.
template <typename Read>
void CheckRefused(const TempDir& dir, const std::string& file_name,
                  const std::vector<BadFile>& cases, const Read& read) {
  for (const BadFile& c : cases) {
    INFO(c.name);
    const std::string path = dir.Write(file_name, c.bytes);
    const auto result = read(path);
    REQUIRE_FALSE(result.ok());
    const Error& e = result.error();
    INFO(e.ToString());
    CHECK(e.file == path);
    if (c.line == kAnyLine) {
      CHECK(e.line > 0);
    } else if (c.line != kLineUnchecked) {
      CHECK(e.line == c.line);
    }
    CHECK(e.field == c.field);
    CHECK(e.message.find(c.message_part) != std::string::npos);
  }
}

// Checks that `read` refuses `missing_path`, a file that does not exist, with an
// error that names it and says it cannot be opened.
template <typename Read>
void CheckMissingRefused(const std::string& missing_path, const Read& read) {
  const auto result = read(missing_path);
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().file == missing_path);
  CHECK(result.error().message.find("cannot open") != std::string::npos);
}

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_REFUSALS_H_
