// What the log tests share: reading a file's lines or records whole, parsing
// one line to a record or an error, and building FLASER and Wean laser lines.
#ifndef AMLOC_TESTS_LOG_LOG_TEST_HELPERS_H_
#define AMLOC_TESTS_LOG_LOG_TEST_HELPERS_H_

#include <catch2/catch.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "engine/log/log_reader.h"

namespace amloc::test {

// The folder of the log excerpts the tests read.
inline const std::string kLogDataDir = std::string(AMLOC_TEST_DATA_DIR) + "/logs";

// Checks each component of `pose` against (x, y, theta), to float precision.
void CheckPose(const Pose2& pose, double x, double y, double theta);

// Checks the line, record and malformed-line counts of `stats`.
void CheckCounts(const LogStats& stats, std::int64_t lines, std::int64_t records,
                 std::int64_t malformed);

// Returns every line of `path` through OpenLineSource.
std::vector<std::string> SourceLines(const std::string& path);

// One result of LogReader::Next(): a record or an error.
struct Item {
  std::optional<LogRecord> record;
  std::optional<Error> error;
};

// Returns everything a reader of `path` yields, up to its end.
std::vector<Item> ReadAll(const std::string& path, LogFormat format = LogFormat::kAuto,
                          LogStats* stats = nullptr);

// Returns the records of type T among `items`.
template <typename T>
std::vector<T> RecordsOf(const std::vector<Item>& items) {
  std::vector<T> out;
  for (const auto& item : items) {
    if (item.record && std::holds_alternative<T>(*item.record)) {
      out.push_back(std::get<T>(*item.record));
    }
  }
  return out;
}

// Returns a text form of `record` with every number at full precision.
std::string Describe(const LogRecord& record);

// Parses `line` as line 7 of "test.log"; REQUIREs an error and returns it.
Error ParseError(const std::string& line, LogFormat format = LogFormat::kCarmen);

// Parses `line` and REQUIREs a record of type T.
template <typename T>
T ParseRecord(const std::string& line, LogFormat format = LogFormat::kCarmen) {
  LogStats stats;
  auto result = ParseLogLine(line, format, "test.log", 1, stats);
  INFO(line.substr(0, 80));
  INFO((result.ok() ? std::string() : result.error().ToString()));
  REQUIRE(result.ok());
  REQUIRE(result.value().has_value());
  REQUIRE(std::holds_alternative<T>(*result.value()));
  return std::get<T>(*result.value());
}

// Returns "FLASER n r.. pose odom ts host ts" with `n` ranges of 1.5.
std::string Flaser(int n);

// Returns a Wean laser line with `n` ranges of 100 cm.
std::string WeanLaser(int n);

}  // namespace amloc::test

#endif  // AMLOC_TESTS_LOG_LOG_TEST_HELPERS_H_
