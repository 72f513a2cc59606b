// Malformed log lines: each error names the file, line and field; the reader
// counts the line and reads on; mangled real lines never crash the parser.
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/log/log_reader.h"
#include "engine/log/scan_reader.h"
#include "tests/log/log_test_helpers.h"
#include "tests/support/files.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

using test::CheckCounts;
using test::Flaser;
using test::ParseError;
using test::ParseRecord;
using test::ReadAll;
using test::ReadBytes;
using test::TempDir;
using test::WeanLaser;
using test::WriteBytes;

const std::string& kDataDir = test::kLogDataDir;

// Checks that `error` is located at test.log line 7, field `field`.
void CheckError(const Error& error, const std::string& field) {
  INFO(error.ToString());
  CHECK(error.file == "test.log");
  CHECK(error.line == 7);
  CHECK(error.field == field);
  CHECK_FALSE(error.message.empty());
  CHECK_THAT(error.ToString(), Catch::StartsWith("test.log:7: " + field + ": "));
}

// A malformed line and the field its error names.
struct BadLine {
  std::string line;
  std::string field;
};

// Checks that each of `lines`, parsed in `format`, gives its error (see CheckError).
void CheckErrors(const std::vector<BadLine>& lines, LogFormat format = LogFormat::kCarmen) {
  for (const BadLine& bad : lines) {
    INFO(bad.line);
    CheckError(ParseError(bad.line, format), bad.field);
  }
}

TEST_CASE("Malformed CARMEN lines name the file, line and field", "[log][malformed]") {
  SECTION("too few fields") {
    CheckErrors({
        {"ODOM 1 2", "ODOM theta"},
        {"ODOM", "ODOM x"},
        {"TRUEPOS 1 2 3 4 5", "TRUEPOS odom_theta"},
        {"PARAM name_only", "PARAM value"},
        {"FLASER", "FLASER n"},
    });
  }
  SECTION("non-numeric fields") {
    CheckErrors({
        {"ODOM 1 2 3abc 0 0 0 1 h 1", "ODOM theta"},
        {"ODOM 1 2 3 fast 0 0 1 h 1", "ODOM tv"},
        {"ODOM 1 2 3 0 0 0 noon h 1", "ODOM ipc_timestamp"},
        {"FLASER 3 1 x 3 0 0 0 0 0 0 1 h 1", "FLASER r2"},
        {"FLASER 3 1 2 3 0 0 0 0 0 0x10 1 h 1", "FLASER odom_theta"},
        {"FLASER 3.0 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"FLASER three 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"ODOM 1 2 +-3 0 0 0 1 h 1", "ODOM theta"},
        {"ODOM 1 2 3.0.1 0 0 0 1 h 1", "ODOM theta"},
    });
  }
  SECTION("counts: negative, absurd, larger than the line") {
    CheckErrors({
        {"FLASER -1 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"FLASER 100001 1 2 3", "FLASER n"},
        {"FLASER 99999999999999999999 1 2", "FLASER n"},
        {"FLASER 184 " + Flaser(180).substr(11), "FLASER n"},
        {"FLASER 190 1 2 3 0 0 0 0 0 0 1 h 1", "FLASER n"},
        {"SONAR 0.3 3 1 2 0 0 0 1 h 1", "SONAR n"},
        {"SONAR 0.3 2 1 2 0 0 0 1 h 1", "SONAR y2"},
        {"ROBOTLASER1 0 -1.5 3 0.75 30 0.01 0 2 1 2 5 1 2 3", "ROBOTLASER1 n"},
        {"ROBOTLASER1 0 -1.5 3 0.75 30 0.01 0 2 1 2 5 1 2 3 0 0 0 0 0 0 0 0 0 0 0",
         "ROBOTLASER1 n_rem"},
    });
    // Without the optional trailer this n would fit: the shift shows at the timestamp.
    const Error shifted = ParseError("FLASER 181 " + Flaser(180).substr(11));
    CheckError(shifted, "FLASER ipc_timestamp");
    CHECK_THAT(shifted.message, Catch::Contains("count"));
  }
  SECTION("a count smaller than the readings shows as extra fields") {
    CheckError(ParseError("FLASER 179 " + Flaser(180).substr(11)), "FLASER");
  }
  SECTION("NaN or inf in a pose, geometry or timestamp") {
    CheckErrors({
        {"TRUEPOS nan 0 0 0 0 0 1 h 1", "TRUEPOS true_x"},
        {"FLASER 2 1 2 inf 0 0 0 0 0 1 h 1", "FLASER x"},
        {"FLASER 2 1 2 0 0 0 0 0 -nan 1 h 1", "FLASER odom_theta"},
        {"ODOM 1 2 3 0 0 0 nan h 1", "ODOM ipc_timestamp"},
        {"SONAR 0.3 1 1.0 0 inf 0 1 h 1", "SONAR y1"},
        {"SONAR 0.3 2 1.0 1.0 0 0 0 0 0 nan 1 h 1", "SONAR theta2"},
        {"ROBOTLASER1 0 -1.5 3 0.75 inf 0.01 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 h 1",
         "ROBOTLASER1 max_range"},
    });
  }
  SECTION("binary garbage") {
    const char kNul[] = "ODOM 1 2\0 3 0 0 0 1 h 1";
    const char kPng[] = "\x89PNG\x0d\x0a\x1a\x0a\x00\x00";
    CheckErrors({
        {std::string(kNul, sizeof(kNul) - 1), "line"},
        {std::string(kPng, sizeof(kPng) - 1), "line"},
        {"ODOM 1 2 3 0 0 0 1 h\xff 1", "line"},
        {"\x1b[31mODOM 1 2 3", "line"},
        {"12.5 3 4", "message name"},
        {"OD-OM 1 2 3", "message name"},
    });
  }
}

TEST_CASE("Malformed Wean lines name the file, line and field", "[log][malformed]") {
  CheckErrors(
      {
          {"O 1 2 3", "O ts"},
          {"O 1 2 3 4 5", "O"},
          {"O 1 2 x 4", "O theta"},
          {"O 1 2 nan 4", "O theta"},
          {WeanLaser(179), "L ts"},
          {WeanLaser(100), "L r102"},
          {WeanLaser(181), "L"},
          {"L 1 2 3 4 5", "L thetal"},
      },
      LogFormat::kWean);
  CHECK(ParseRecord<LaserRecord>(WeanLaser(180), LogFormat::kWean).ranges.size() == 180);
}

TEST_CASE("The reader reports a malformed line and reads on", "[log][malformed]") {
  TempDir dir;
  const std::string path = dir.File("bad.log");
  const char kBytes[] =
      "ODOM 1 2 3 0 0 0 1 h 1\n"
      "FLASER 190 1 2 3 0 0 0 0 0 0 1 h 1\n"
      "ODOM 1 2 \0 0 0 0 1 h 1\n"
      "TRUEPOS nan 0 0 0 0 0 1 h 1\n"
      "# fine\n"
      "ODOM 4 5 6 0 0 0 2 h 2\n"
      "FLASER 180 1.0 1.0 1.";
  WriteBytes(path, std::string(kBytes, sizeof(kBytes) - 1));
  LogStats stats;
  const auto items = ReadAll(path, LogFormat::kAuto, &stats);
  REQUIRE(items.size() == 6);
  CHECK(std::holds_alternative<OdometryRecord>(*items[0].record));
  REQUIRE(items[1].error);
  CHECK(items[1].error->file == path);
  CHECK(items[1].error->line == 2);
  CHECK(items[1].error->field == "FLASER n");
  REQUIRE(items[2].error);
  CHECK(items[2].error->line == 3);
  CHECK(items[2].error->field == "line");
  REQUIRE(items[3].error);
  CHECK(items[3].error->line == 4);
  CHECK(items[3].error->field == "TRUEPOS true_x");
  REQUIRE(items[4].record);
  CHECK(std::get<OdometryRecord>(*items[4].record).odom.x == 4);
  // The log ends in the middle of a scan.
  REQUIRE(items[5].error);
  CHECK(items[5].error->line == 7);
  CHECK(items[5].error->field == "FLASER n");
  CheckCounts(stats, 7, 2, 4);
}

TEST_CASE("Mangled real lines never crash the parser", "[log][malformed]") {
  const std::string text =
      ReadBytes(kDataDir + "/intel_excerpt.log") + "\n" + ReadBytes(kDataDir + "/wean_excerpt.log");
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  REQUIRE(lines.size() > 40);
  std::uint32_t state = 12345;
  const auto next_random = [&state]() {  // a fixed LCG, so failures repeat
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string line = lines[next_random() % lines.size()];
    const int edits = 1 + static_cast<int>(next_random() % 4);
    for (int e = 0; e < edits && !line.empty(); ++e) {
      const std::size_t at = next_random() % line.size();
      switch (next_random() % 4) {
        case 0:  // any byte
          line[at] = static_cast<char>(next_random() & 0xff);
          break;
        case 1:  // cut the line short
          line.resize(at);
          break;
        case 2:  // drop a byte
          line.erase(at, 1);
          break;
        default:  // a separator or a sign
          line[at] = " -e.+n"[next_random() % 6];
          break;
      }
    }
    LogStats stats;
    const auto result = ParseLogLine(line, LogFormat::kAuto, "fuzz.log", trial + 1, stats);
    if (!result.ok()) {
      ++errors;
      CHECK(result.error().file == "fuzz.log");
      CHECK(result.error().line == trial + 1);
      CHECK_FALSE(result.error().field.empty());
    }
  }
  CHECK(errors > 100);
}

}  // namespace
}  // namespace amloc

namespace amloc {
namespace {

TEST_CASE("A file that is neither a CARMEN nor a Wean log is named as such", "[log][malformed]") {
  TempDir dir;
  SECTION("after the first lines, without reading on") {
    std::string csv = "step,time,x,y\n";
    for (int i = 0; i < 40; ++i) csv += std::to_string(i) + ",0.5,1,2\n";
    const std::string path = dir.File("poses.csv");
    WriteBytes(path, csv);
    ScanReader reader = ScanReader::Open(path, LogFormat::kAuto, SensorKind::kLaser).value();
    int errors = 0;
    while (true) {
      auto scan = reader.Next();
      if (!scan.ok()) {
        ++errors;
        continue;
      }
      if (!scan.value()) break;
    }
    CHECK(errors == ScanReader::kNotALogLines);
    REQUIRE_FALSE(reader.format_verdict().ok());
    const Error& verdict = reader.format_verdict().error();
    CHECK(verdict.file == path);
    CHECK(verdict.message.find("neither a CARMEN nor a CMU Wean log") != std::string::npos);
    CHECK(verdict.message.find("line 1, ") != std::string::npos);
  }
  SECTION("a short one at its end; a log with one record is a log") {
    const std::string path = dir.File("short.csv");
    WriteBytes(path, "a,b\nc,d\n");
    auto first = FirstScan(path, LogFormat::kAuto, SensorKind::kLaser);
    REQUIRE_FALSE(first.ok());
    CHECK(first.error().message.find("only 2 malformed lines") != std::string::npos);
    const std::string log = dir.File("one.log");
    WriteBytes(log, "a,b\nODOM 1 2 3 0 0 0 1 h 1\n");
    ScanReader reader = ScanReader::Open(log, LogFormat::kAuto, SensorKind::kLaser).value();
    while (true) {
      auto scan = reader.Next();
      if (scan.ok() && !scan.value()) break;
    }
    CHECK(reader.format_verdict().ok());
  }
}

}  // namespace
}  // namespace amloc
