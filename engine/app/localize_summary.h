// What `amloc localize` reports about one run: a typed summary, written as the
// summary JSON (docs: README "Outputs") by ToJson.
#ifndef AMLOC_ENGINE_APP_LOCALIZE_SUMMARY_H_
#define AMLOC_ENGINE_APP_LOCALIZE_SUMMARY_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/eval/localization_metrics.h"
#include "engine/filter/markov_filter.h"
#include "engine/log/log_reader.h"
#include "engine/net/reconnecting_source.h"

namespace amloc {

struct LocalizeSummary {
  static constexpr int kMalformedListed = 5;  // malformed lines named in warnings and here

  bool complete = true;
  std::string stopped;  // why the run ended early; empty when complete
  int steps = 0;        // sensor updates
  Pose2 final_pose;     // the last estimate of the robot (world)
  double final_entropy = 0;
  LocalizationMetrics metrics;           // against the log's truth, where it has one
  std::optional<StepError> error_final;  // the last update's error, where it had truth
  ModeCollapse mode;
  Tolerance tolerance;
  struct Timing {
    double total_s = 0;
    double model_s = 0;        // casting the range tables
    double per_update_ms = 0;  // mean over the updates
  } timing;
  struct Grid {
    int nx = 0, ny = 0, ntheta = 0;
    double xy_res = 0;
    std::size_t cells = 0;
    std::size_t free_xy_cells = 0;
  } grid;
  // How the belief was held, and for the adaptive one what it did.
  struct RepresentationInfo {
    std::string name;  // "dense" or "adaptive"
    double coarse_xy_res_m = 0;
    int coarse_angles = 0;
    int handoffs = 0;   // times the belief moved from the coarse level to the tiles
    int respreads = 0;  // … and back
    std::size_t peak_tiles = 0;
    std::int64_t tiles_cast = 0;
  } representation;
  std::string backend;      // what ran (after a mid-run Vulkan failure, the CPU)
  std::string simd_target;  // the Highway target the CPU kernels dispatched to
  struct Sensor {
    std::string kind;
    std::size_t beams = 0;
    std::size_t range_tables = 0;
    double max_range = 0;
    int bins = 0;
  } sensor;
  ReadingCounts readings;
  struct Log {
    std::string file;  // the log, or the live robot's address
    LogStats stats;
    int other_sensor_scans = 0;
    int timestamps_backwards = 0;
    std::vector<std::int64_t> first_malformed_lines;  // line numbers, up to kMalformedListed
    // A live robot with --reconnect: the drops it came back from.
    std::optional<LinkGaps> link;
  } log;
  int resets = 0;  // times the belief died and restarted uniform
  double recovery = 0;
  struct ActiveSensing {
    std::string policy, method;
    std::uint64_t seed = 0;
  } active_sensing;
  double peak_rss_mb = 0;
  std::string map;

  // Returns the last update's error as {xy_m, theta_deg}, or null without truth.
  nlohmann::json ErrorFinalJson() const;
  // Returns the summary as the JSON object of the summary file.
  nlohmann::json ToJson() const;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_LOCALIZE_SUMMARY_H_
