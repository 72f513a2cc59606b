// Output folders made with their parents, and output files checked before a run's
// work: each refusal names the path and the option it came from.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "engine/io/directory.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::TempDir;

TEST_CASE("EnsureDirectory makes missing parents and refuses a file in the way", "[io][dir]") {
  TempDir dir;
  const std::string nested = dir.File("a/b/c");
  REQUIRE(EnsureDirectory(nested, "png_dir").ok());
  CHECK(std::filesystem::is_directory(nested));
  CHECK(EnsureDirectory(nested, "png_dir").ok());  // exists already: fine
  const std::string file = dir.Write("plain", "x");
  const Status refused = EnsureDirectory(file, "png_dir");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().file == file);
  CHECK(refused.error().field == "png_dir");
  CHECK(refused.error().code == ErrorCode::kIo);
  CHECK_FALSE(EnsureDirectory("", "out_dir").ok());
}

TEST_CASE("CheckWritable wants an existing, writable folder and not a folder itself",
          "[io][dir]") {
  TempDir dir;
  CHECK(CheckWritable("", "summary_json").ok());  // not asked for
  CHECK(CheckWritable(dir.File("s.json"), "summary_json").ok());
  const Status missing = CheckWritable(dir.File("nodir/s.json"), "summary_json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().field == "summary_json");
  CHECK_THAT(missing.error().message, Catch::Contains("does not exist"));
  const Status folder = CheckWritable(dir.path(), "poses_csv");
  REQUIRE_FALSE(folder.ok());
  CHECK_THAT(folder.error().message, Catch::Contains("is a directory"));
}

}  // namespace
}  // namespace amloc
