// The fuzz targets of tests/fuzz run over the stored seed corpus
// (tests/data/fuzz_corpus/NAME) and every input a fuzzer or sanitizer once broke
// a parser with (tests/data/fuzz_regressions/NAME), in the normal build, so a
// regression fails the ordinary suite and not only a fuzzing run; and the fixed
// findings, each with the behaviour now promised.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/map/image_reader.h"
#include "engine/map/map_loader.h"
#include "engine/sim/robot_commands.h"
#include "tests/fuzz/fuzz_targets.h"
#include "tests/support/files.h"

namespace amloc {
namespace {

namespace fs = std::filesystem;

const fs::path kData = AMLOC_TEST_DATA_DIR;

// Checks that reading `input` gave an error that names it and `field`; returns the error.
template <typename T>
Error RequireRefused(const Result<T>& result, const fs::path& input, const std::string& field) {
  REQUIRE_FALSE(result.ok());
  INFO(result.error().ToString());
  CHECK(result.error().file == input.string());
  CHECK(result.error().field == field);
  return result.error();
}

// Returns the files of `dir` (none when it does not exist), sorted.
std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_CASE("Every fuzz target runs its seed corpus and its regressions cleanly",
          "[bad_inputs][fuzz]") {
  int regressions = 0;
  for (const fuzz::FuzzTarget& target : fuzz::AllFuzzTargets()) {
    const std::vector<fs::path> seeds = FilesIn(kData / "fuzz_corpus" / target.name);
    INFO("target " << target.name);
    CHECK(seeds.size() >= 1);  // every target has seeds
    std::vector<fs::path> inputs = seeds;
    for (const fs::path& p : FilesIn(kData / "fuzz_regressions" / target.name)) {
      inputs.push_back(p);
      ++regressions;
    }
    for (const fs::path& input : inputs) {
      INFO("input " << input.string());
      const std::string bytes = test::ReadBytes(input.string());
      // A broken promise aborts the program (see fuzz_targets.h).
      CHECK(target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()) == 0);
    }
  }
  CHECK(regressions >= 3);
}

TEST_CASE("Fuzz finding: a Wean map header with absurd sizes is refused, not overflowed",
          "[bad_inputs][fuzz][wean]") {
  // size_x · size_y overflowed a long (undefined behaviour) before the size check.
  const fs::path input = kData / "fuzz_regressions" / "wean_map" / "size_overflow.dat";
  const Error error = RequireRefused(LoadWeanMap(input.string()), input, "global_map[0]");
  CHECK(error.line == 5);
  CHECK_THAT(error.message, Catch::Contains("too large"));
}

TEST_CASE("Fuzz finding: a sonar index beyond int is refused, not cast",
          "[bad_inputs][fuzz][protocol]") {
  // static_cast<int>(1e20) was undefined behaviour.
  for (const char* line : {"SONAR 1e20", "sonar 4294967296", "SONAR 1048577", "SONAR -1",
                           "SONAR 2.5", "SONAR inf", "SONAR nan"}) {
    INFO(line);
    const Result<RobotCommand> command = ParseRobotCommand(line);
    REQUIRE_FALSE(command.ok());
    CHECK(command.error().field == "k");
  }
  const Result<RobotCommand> ok = ParseRobotCommand("SONAR 1048576");
  REQUIRE(ok.ok());
  CHECK(ok.value().sonar == 1048576);
}

TEST_CASE("Fuzz finding: a PNG header with 2^32 - 1 x 2^32 - 1 pixels is refused, not overflowed",
          "[bad_inputs][fuzz][png]") {
  // width · height overflowed a signed 64-bit product (undefined behaviour).
  const fs::path input = kData / "fuzz_regressions" / "image" / "png_ihdr_size_overflow.png";
  const Error error = RequireRefused(ReadImage(input.string()), input, "size");
  CHECK_THAT(error.message,
             Catch::Contains("4294967295 x 4294967295") && Catch::Contains("exceeds the limit"));
}

TEST_CASE("A small PNG that claims a huge image is refused before its pixels are allocated",
          "[bad_inputs][png]") {
  // 16000 x 16000 RGBA (1 GB of pixels, within the 2^28-pixel cap) in 45 bytes:
  // a valid signature, IHDR (with its CRC) and IEND, no IDAT.
  const fs::path input = kData / "bad_inputs" / "claims_16000x16000.png";
  const Error error = RequireRefused(ReadImage(input.string()), input, "size");
  CHECK_THAT(error.message, Catch::Contains("16000 x 16000"));
  CHECK_THAT(error.message, Catch::Contains("bytes of compressed data"));
}

}  // namespace
}  // namespace amloc
