#include "cli/flag_names.h"

#include <map>

namespace amloc::cli {

std::string FlagForField(const std::string& field) {
  // Engine option field → command-line flag, for the fields whose errors reach users.
  static const std::map<std::string, std::string> kFlags = {
      {"active_sensing", "--active-sensing"},
      {"angles", "--angles"},
      {"backend", "--backend"},
      {"belief_out", "--belief-out"},
      {"connect", "--connect"},
      {"entropy_method", "--entropy-method"},
      {"figures_dir", "--figures"},
      {"memory_limit_gb", "--memory-limit-gb"},
      {"method", "--method"},
      {"out_dir", "--out"},
      {"png_dir", "--png"},
      {"prior_belief", "--belief"},
      {"poses_csv", "--poses"},
      {"readings", "--readings"},
      {"representation", "--representation"},
      {"runs", "--runs"},
      {"sensor", "--sensor"},
      {"serve", "--serve"},
      {"start", "--start"},
      {"start_region", "--start-region"},
      {"start_scans", "--starts"},
      {"steps", "--steps"},
      {"summary_json", "--summary"},
      {"waypoints", "--waypoints"},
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
