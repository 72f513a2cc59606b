// Bad inputs and failures in the middle of a localization run, in process, on
// the first scans of the real Intel log (tests/data/intel_head.log.gz) at a
// coarse grid: timestamps that go back, NaN/inf/negative/huge ranges, a malformed
// line under --strict late in the log, and an output folder that vanishes. Each
// run keeps the poses so far and a summary that says what happened.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "engine/app/localize_run.h"
#include "engine/log/log_reader.h"
#include "tests/support/files.h"
#include "tests/support/intel.h"
#include "tests/support/temp_dir.h"

namespace amloc {
namespace {

namespace fs = std::filesystem;
using test::ReadJson;
using test::ReadLines;
using test::Split;
using test::TempDir;
using test::WriteLines;

// Returns the lines of the Intel head log up to and including the TRUEPOS of its
// `scans`-th FLASER.
std::vector<std::string> IntelLines(int scans) {
  Result<std::unique_ptr<LineSource>> source = OpenLineSource(test::IntelLogPath());
  REQUIRE(source.ok());
  std::vector<std::string> lines;
  int flasers = 0;
  while (std::optional<std::string> line = source.value()->NextLine()) {
    lines.push_back(*line);
    if (line->rfind("FLASER ", 0) == 0) ++flasers;
    if (flasers == scans && line->rfind("TRUEPOS ", 0) == 0) break;
  }
  REQUIRE(flasers == scans);
  return lines;
}

// Returns the index in `lines` of the `k`-th (1-based) line starting with `prefix`.
std::size_t NthLine(const std::vector<std::string>& lines, const std::string& prefix, int k) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(prefix, 0) == 0 && --k == 0) return i;
  }
  FAIL("no such line");
  return 0;
}

// Returns the Intel options at 0.4 m and 36 headings on `log`, writing poses and summary to `dir`.
LocalizeOptions CoarseOptions(const TempDir& dir, const std::string& log) {
  LocalizeOptions options = test::IntelLaserOptions(log, 0.4, 36);
  test::WriteOutputsIn(dir, &options);
  return options;
}

// Replaces the ipc timestamp (the third field from the end) of a CARMEN line.
std::string WithTimestamp(const std::string& line, const std::string& timestamp) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; in >> f;) fields.push_back(f);
  REQUIRE(fields.size() > 3);
  fields[fields.size() - 3] = timestamp;
  std::string out;
  for (const std::string& f : fields) out += (out.empty() ? "" : " ") + f;
  return out;
}

TEST_CASE("Timestamps that go back are kept, counted and warned about", "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_time");
  std::vector<std::string> lines = IntelLines(8);
  const std::string plain = WriteLines(dir.File("plain.log"), lines);
  const std::size_t fourth = NthLine(lines, "FLASER ", 4);
  lines[fourth] = WithTimestamp(lines[fourth], "1.0");  // long before the third scan
  const std::string shuffled = WriteLines(dir.File("backwards.log"), lines);

  LocalizeOptions options = CoarseOptions(dir, plain);
  options.outputs.poses_csv = dir.File("plain.csv");
  REQUIRE(RunLocalize(options, nullptr).ok());
  options = CoarseOptions(dir, shuffled);
  std::vector<std::string> warnings;
  Result<LocalizeSummary> run = RunLocalize(options, [&](const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kWarning) warnings.push_back(p.message);
  });
  if (!run.ok()) FAIL(run.error().ToString());
  CHECK(run.value().steps == 8);
  CHECK(run.value().complete);
  CHECK(run.value().log.timestamps_backwards == 1);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("update 4") && Catch::Contains("before"));

  // The filter follows line order and odometry: only the time column differs.
  const std::vector<std::string> a = ReadLines(dir.File("plain.csv"));
  const std::vector<std::string> b = ReadLines(options.outputs.poses_csv);
  REQUIRE(a.size() == 9);
  REQUIRE(b.size() == 9);
  for (std::size_t i = 1; i < a.size(); ++i) {
    std::vector<std::string> ra = Split(a[i]), rb = Split(b[i]);
    REQUIRE(ra.size() == rb.size());
    if (i == 4) {
      CHECK(rb[1] == "1.000000");
      CHECK(ra[1] != rb[1]);
    }
    ra[1] = rb[1] = "";
    CHECK(ra == rb);
  }
}

TEST_CASE("Malformed lines are skipped: the first five named and the rest counted",
          "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_malformed");
  std::vector<std::string> lines = IntelLines(6);
  // Eight malformed lines, one after each of the first eight lines (1-based lines
  // 2, 4, …, 16 of the file written).
  for (int k = 0; k < 8; ++k) lines.insert(lines.begin() + 2 * k + 1, "ODOM 1 2 three 0 0 0 1 h 1");
  const std::string log = WriteLines(dir.File("malformed.log"), lines);
  std::vector<std::string> warnings;
  Result<LocalizeSummary> run =
      RunLocalize(CoarseOptions(dir, log), [&](const LocalizeProgress& p) {
        if (p.stage == LocalizeProgress::Stage::kWarning) warnings.push_back(p.message);
      });
  if (!run.ok()) FAIL(run.error().ToString());
  CHECK(run.value().steps == 6);
  CHECK(run.value().log.stats.malformed == 8);
  CHECK(run.value().log.first_malformed_lines == std::vector<std::int64_t>{2, 4, 6, 8, 10});
  REQUIRE(warnings.size() == 6);
  CHECK_THAT(warnings[0], Catch::Contains("malformed.log:2"));
  CHECK_THAT(warnings[5], Catch::Contains("3 more malformed lines") && Catch::Contains("8 in all"));
  const nlohmann::json summary = ReadJson(dir.File("summary.json"));
  CHECK(summary["log"]["first_malformed_lines"] == nlohmann::json({2, 4, 6, 8, 10}));
}

TEST_CASE("A log of the other sensor kind says which it has", "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_other_sensor");
  LocalizeOptions options = CoarseOptions(dir, test::IntelLogPath());
  options.world.sensor = SensorKind::kSonar;
  Result<LocalizeSummary> run = RunLocalize(options, nullptr);
  REQUIRE_FALSE(run.ok());
  CHECK(run.error().field == "sensor");
  CHECK_THAT(run.error().message, Catch::Contains("no sonar scans") &&
                                      Catch::Contains("60 laser scans") &&
                                      Catch::Contains("try {sensor} laser"));
}

TEST_CASE("NaN, infinite, negative, zero and huge ranges are counted no-readings",
          "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_ranges");
  std::vector<std::string> lines = IntelLines(4);
  // The third scan's 180 ranges: 45 NaN, 45 inf, 45 negative, 44 huge and one 0.
  const std::size_t third = NthLine(lines, "FLASER ", 3);
  std::istringstream in(lines[third]);
  std::vector<std::string> fields;
  for (std::string f; in >> f;) fields.push_back(f);
  REQUIRE(fields[1] == "180");
  const char* kinds[] = {"nan", "inf", "-1.5", "1e308"};
  for (int k = 0; k < 180; ++k) fields[2 + k] = k == 179 ? "0" : kinds[k / 45];
  std::string line;
  for (const std::string& f : fields) line += (line.empty() ? "" : " ") + f;
  lines[third] = line;
  const LocalizeOptions options = CoarseOptions(dir, WriteLines(dir.File("ranges.log"), lines));
  Result<LocalizeSummary> run = RunLocalize(options, nullptr);
  if (!run.ok()) FAIL(run.error().ToString());
  const ReadingCounts& readings = run.value().readings;
  INFO(run.value().ToJson()["readings"].dump());
  // 24 of the 180 beams are used (every 7.5th), 6 from each quarter.
  CHECK(readings.not_finite == 12);
  CHECK(readings.non_positive >= 6);
  CHECK(readings.beyond_max >= 5);
  CHECK(readings.used > 0);
  CHECK(run.value().steps == 4);
  // The update with no readings at all still wrote its row.
  const std::vector<std::string> rows = ReadLines(options.outputs.poses_csv);
  REQUIRE(rows.size() == 5);
  CHECK(Split(rows[3])[9] == "0");
}

TEST_CASE(
    "A malformed line under --strict late in the log keeps the poses and an incomplete summary",
    "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_strict");
  std::vector<std::string> lines = IntelLines(10);
  // After the 6th scan's TRUEPOS: a FLASER whose count is larger than the line.
  const std::size_t at = NthLine(lines, "TRUEPOS ", 6) + 1;
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), "FLASER 90 1.0 2.0 3.0");
  LocalizeOptions options = CoarseOptions(dir, WriteLines(dir.File("late.log"), lines));
  options.input.strict = true;
  options.outputs.belief_out = dir.File("belief.npy");
  Result<LocalizeSummary> run = RunLocalize(options, nullptr);
  REQUIRE_FALSE(run.ok());
  INFO(run.error().ToString());
  CHECK(run.error().file == options.input.log_path);
  CHECK(run.error().line == static_cast<int>(at) + 1);
  CHECK(run.error().field == "FLASER n");

  // Scans 1-5 were updated (the 6th was still waiting for a possible TRUEPOS).
  const std::vector<std::string> rows = ReadLines(options.outputs.poses_csv);
  REQUIRE(rows.size() >= 6);
  CHECK(rows.size() <= 7);
  const nlohmann::json summary = ReadJson(options.outputs.summary_json);
  CHECK(summary["complete"] == false);
  CHECK_THAT(summary["stopped"].get<std::string>(),
             Catch::Contains("late.log:" + std::to_string(at + 1)) && Catch::Contains("FLASER n"));
  CHECK(summary["steps"].get<int>() == static_cast<int>(rows.size()) - 1);
  CHECK(fs::exists(options.outputs.belief_out));
  CHECK(fs::exists(dir.File("belief.json")));
}

TEST_CASE("A gzip log cut mid-stream keeps the poses so far and an incomplete summary",
          "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_truncated");
  const std::string bytes = test::ReadBytes(test::IntelLogPath());
  REQUIRE(bytes.size() > 1000);
  const std::string cut = dir.Write("cut.log.gz", bytes.substr(0, bytes.size() / 2));
  LocalizeOptions options = CoarseOptions(dir, cut);
  Result<LocalizeSummary> run = RunLocalize(options, nullptr);
  REQUIRE_FALSE(run.ok());
  INFO(run.error().ToString());
  CHECK_THAT(run.error().message, Catch::Contains("truncated gzip"));
  const std::vector<std::string> rows = ReadLines(options.outputs.poses_csv);
  CHECK(rows.size() > 2);
  const nlohmann::json summary = ReadJson(options.outputs.summary_json);
  CHECK(summary["complete"] == false);
  CHECK_THAT(summary["stopped"].get<std::string>(),
             Catch::Contains("cut.log.gz:") && Catch::Contains("truncated gzip"));
  CHECK(summary["steps"].get<int>() == static_cast<int>(rows.size()) - 1);
}

TEST_CASE("An output folder that vanishes mid-run stops it with the other outputs written",
          "[bad_inputs][localize]") {
  TempDir dir("amloc_bad_inputs_vanish");
  LocalizeOptions options = CoarseOptions(dir, WriteLines(dir.File("log.log"), IntelLines(8)));
  options.outputs.png_dir = dir.File("png");
  fs::create_directories(options.outputs.png_dir);
  Result<LocalizeSummary> run = RunLocalize(options, [&](const LocalizeProgress& p) {
    if (p.stage == LocalizeProgress::Stage::kStep && p.step == 3)
      fs::remove_all(options.outputs.png_dir);
  });
  REQUIRE_FALSE(run.ok());
  INFO(run.error().ToString());
  CHECK_THAT(run.error().ToString(), Catch::Contains("belief_00004.png"));
  // The 4th row was written (and flushed) before its picture failed.
  const std::vector<std::string> rows = ReadLines(options.outputs.poses_csv);
  CHECK(rows.size() == 5);
  const nlohmann::json summary = ReadJson(options.outputs.summary_json);
  CHECK(summary["complete"] == false);
  CHECK(summary["steps"] == 4);
  CHECK_THAT(summary["stopped"].get<std::string>(), Catch::Contains("belief_00004.png"));
  // No temporary file is left beside the summary.
  CHECK_FALSE(fs::exists(options.outputs.summary_json + ".tmp"));
}

}  // namespace
}  // namespace amloc
