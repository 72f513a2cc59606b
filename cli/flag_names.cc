#include "cli/flag_names.h"

#include <map>

namespace amloc::cli {

std::string FlagForField(const std::string& field) {
  // Engine option field → command-line flag, for the fields whose errors reach users.
  static const std::map<std::string, std::string> kFlags = {
      {"active_sensing", "--active-sensing"},
      {"angles", "--angles"},
      {"backend", "--backend"},
      {"connect", "--connect"},
      {"figures_dir", "--figures"},
      {"method", "--method"},
      {"out_dir", "--out"},
      {"readings", "--readings"},
      {"runs", "--runs"},
      {"serve", "--serve"},
      {"start", "--start"},
      {"start_region", "--start-region"},
      {"start_scans", "--starts"},
      {"waypoints", "--waypoints"},
      {"xy_res", "--xy-res"},
  };
  const auto found = kFlags.find(field);
  return found == kFlags.end() ? field : found->second;
}

Error WithFlagNames(Error error) {
  error.field = FlagForField(error.field);
  return error;
}

}  // namespace amloc::cli
