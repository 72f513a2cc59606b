#include "cli/flag_names.h"

#include <map>

namespace amloc::cli {

std::string FlagForField(const std::string& field) {
  // Engine option field → command-line flag, for the fields whose errors reach users.
  static const std::map<std::string, std::string> kFlags = {
      {"active_sensing", "--active-sensing"},
      {"angles", "--angles"},
      {"backend", "--backend"},
      {"beams", "--beams"},
      {"belief_csv", "--belief-series"},
      {"belief_out", "--belief-out"},
      {"checkpoint", "--checkpoint"},
      {"connect", "--connect"},
      {"decisions_csv", "--decisions"},
      {"entropy_method", "--entropy-method"},
      {"figures_dir", "--figures"},
      {"hit_sigma", "--hit-sigma"},
      {"laser_max_range", "--laser-max-range"},
      {"memory_limit_gb", "--memory-limit-gb"},
      {"method", "--method"},
      {"out_dir", "--out"},
      {"path_csv", "--path"},
      {"png_dir", "--figures"},
      {"figures_theta", "--figures-theta"},
      {"poses_csv", "--poses"},
      {"prior_belief", "--belief"},
      {"range_bin", "--range-bin"},
      {"readings", "--readings"},
      {"reconnect", "--reconnect"},
      {"recoveries", "--recovery"},
      {"representation", "--representation"},
      {"resume", "--resume"},
      {"runs", "--runs"},
      {"sensor", "--sensor"},
      {"serve", "--serve"},
      {"shard", "--shard"},
      {"short_lambda", "--short-lambda"},
      {"sonar_max_range", "--sonar-max-range"},
      {"start", "--start"},
      {"start_region", "--start-region"},
      {"start_scans", "--starts"},
      {"steps", "--steps"},
      {"summary_json", "--summary"},
      {"validate", "--validate"},
      {"waypoints", "--waypoints"},
      {"weight_hit", "--weight-hit"},
      {"weight_max", "--weight-max"},
      {"weight_random", "--weight-random"},
      {"weight_short", "--weight-short"},
      {"xy_res", "--xy-res"},
  };
  const auto found = kFlags.find(field);
  return found == kFlags.end() ? field : found->second;
}

Error WithFlagNames(Error error) {
  error.field = FlagForField(error.field);
  error.message = ReplaceOptionNames(error.message, FlagForField);
  return error;
}

}  // namespace amloc::cli
