// Line sources: plain and gzip files split into lines, unreadable and truncated
// files, and the cap on a line's length.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "engine/log/log_reader.h"
#include "tests/log/log_test_helpers.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::Describe;
using test::ReadAll;
using test::ReadBytes;
using test::SourceLines;
using test::TempDir;
using test::WriteBytes;
using test::WriteGzip;

const std::string& kDataDir = test::kLogDataDir;

TEST_CASE("Line sources split plain text into lines", "[log][lines]") {
  TempDir dir;
  SECTION("LF, CRLF, blank lines and a last line without end-of-line") {
    const std::string path = dir.File("a.txt");
    WriteBytes(path, "one\r\ntwo\n\nthree\r\n  \nlast");
    CHECK(SourceLines(path) == std::vector<std::string>{"one", "two", "", "three", "  ", "last"});
  }
  SECTION("an empty file has no lines") {
    const std::string path = dir.File("empty.txt");
    WriteBytes(path, "");
    CHECK(SourceLines(path).empty());
  }
  SECTION("a one-byte file") {
    const std::string path = dir.File("x.txt");
    WriteBytes(path, "x");
    CHECK(SourceLines(path) == std::vector<std::string>{"x"});
  }
  SECTION("lines longer than any buffer") {
    const std::string path = dir.File("long.txt");
    const std::string long_line(1000003, 'a');
    WriteBytes(path, "short\n" + long_line + "\r\n" + long_line);
    const auto lines = SourceLines(path);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "short");
    CHECK(lines[1] == long_line);
    CHECK(lines[2] == long_line);
  }
  SECTION("a NUL byte stays inside its line") {
    const std::string path = dir.File("nul.txt");
    const char kBytes[] = "ab\0cd\nnext\n";
    WriteBytes(path, std::string(kBytes, sizeof(kBytes) - 1));
    const auto lines = SourceLines(path);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0] == std::string("ab\0cd", 5));
    CHECK(lines[1] == "next");
  }
}

TEST_CASE("A file that cannot be opened is an error naming it", "[log][lines]") {
  TempDir dir;
  const std::string missing = dir.File("no_such.log");
  auto source = OpenLineSource(missing);
  REQUIRE_FALSE(source.ok());
  CHECK(source.error().file == missing);
  CHECK_THAT(source.error().ToString(), Catch::Contains("no_such.log"));
  auto reader = LogReader::Open(missing);
  REQUIRE_FALSE(reader.ok());
  CHECK(reader.error().file == missing);

  auto folder = OpenLineSource(dir.File(""));
  CHECK_FALSE(folder.ok());
}

TEST_CASE("Gzip files read the same as plain ones", "[log][gzip]") {
  TempDir dir;
  const std::string plain = kDataDir + "/intel_excerpt.log";
  const std::string gz = dir.File("intel_excerpt.log.gz");
  WriteGzip(gz, ReadBytes(plain));
  REQUIRE(ReadBytes(gz).substr(0, 2) == "\x1f\x8b");
  CHECK(SourceLines(gz) == SourceLines(plain));

  LogStats plain_stats, gz_stats;
  const auto plain_items = ReadAll(plain, LogFormat::kAuto, &plain_stats);
  const auto gz_items = ReadAll(gz, LogFormat::kAuto, &gz_stats);
  REQUIRE(plain_items.size() == gz_items.size());
  for (std::size_t i = 0; i < plain_items.size(); ++i) {
    REQUIRE(plain_items[i].record);
    REQUIRE(gz_items[i].record);
    CHECK(Describe(*plain_items[i].record) == Describe(*gz_items[i].record));
  }
  CHECK(gz_stats.lines == plain_stats.lines);
  CHECK(gz_stats.records == plain_stats.records);

  SECTION("CRLF and a missing last end-of-line inside gzip") {
    const std::string path = dir.File("crlf.gz");
    WriteGzip(path, "a\r\nb\nc");
    CHECK(SourceLines(path) == std::vector<std::string>{"a", "b", "c"});
  }
}

TEST_CASE("A truncated gzip log delivers its whole lines, then ends with an error",
          "[log][gzip][bad_inputs]") {
  TempDir dir;
  const std::string plain = kDataDir + "/intel_excerpt.log";
  const std::string whole = dir.File("whole.log.gz");
  WriteGzip(whole, ReadBytes(plain));
  const std::string bytes = ReadBytes(whole);
  const std::vector<std::string> want = SourceLines(plain);

  auto intact = OpenLineSource(whole);
  REQUIRE(intact.ok());
  while (intact.value()->NextLine()) {
  }
  CHECK(intact.value()->status().ok());

  for (const double keep : {0.3, 0.6, 0.95}) {
    INFO("kept " << keep << " of the compressed bytes");
    const std::string cut = dir.File("cut.log.gz");
    WriteBytes(cut, bytes.substr(0, static_cast<std::size_t>(keep * bytes.size())));
    auto source = OpenLineSource(cut);
    REQUIRE(source.ok());
    std::vector<std::string> got;
    while (auto line = source.value()->NextLine()) got.push_back(*line);
    // Only whole lines, and the same as the plain file's first ones.
    REQUIRE(got.size() < want.size());
    CHECK(std::equal(got.begin(), got.end(), want.begin()));
    const Status& status = source.value()->status();
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().file == cut);
    CHECK(status.error().line == static_cast<int>(got.size()) + 1);
    CHECK_THAT(status.error().message, Catch::Contains("truncated gzip"));
    // The reader passes the source's verdict on.
    auto reader = LogReader::Open(cut);
    REQUIRE(reader.ok());
    while (true) {
      auto next = reader.value()->Next();
      if (next.ok() && !next.value()) break;
    }
    CHECK_FALSE(reader.value()->source_status().ok());
  }
}

TEST_CASE("A line longer than the cap ends a file's lines with an error naming it",
          "[log][bad_inputs]") {
  TempDir dir;
  for (const bool gzip : {false, true}) {
    INFO((gzip ? "gzip" : "plain"));
    const std::string path = dir.File(gzip ? "long.log.gz" : "long.log");
    const std::string text = "ODOM 1 2 3\nODOM 4 5 6\n" + std::string(300, 'x') + "\nODOM 7 8 9\n";
    if (gzip) {
      WriteGzip(path, text);
    } else {
      WriteBytes(path, text);
    }
    auto source = OpenLineSource(path, 100);
    REQUIRE(source.ok());
    std::vector<std::string> got;
    while (auto line = source.value()->NextLine()) got.push_back(*line);
    CHECK(got == std::vector<std::string>{"ODOM 1 2 3", "ODOM 4 5 6"});
    const Status& status = source.value()->status();
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().line == 3);
    CHECK_THAT(status.error().message, Catch::Contains("longer than 100 bytes"));
    // Under the default cap the same file reads whole.
    CHECK(SourceLines(path).size() == 4);
  }
}

}  // namespace
}  // namespace amloc
