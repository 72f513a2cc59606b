#include "tests/support/intel.h"

namespace amloc::test {

std::string IntelMapPath() { return AMLOC_INTEL_MAP; }

std::string IntelLogPath() { return AMLOC_INTEL_LOG; }

LocalizeOptions IntelLaserOptions(const std::string& log, double xy_res, int angles) {
  LocalizeOptions options;
  options.map_path = IntelMapPath();
  options.log_path = log;
  options.sensor = SensorKind::kLaser;
  options.laser.beams = 24;
  options.xy_res = xy_res;
  options.angles = angles;
  return options;
}

void WriteOutputsIn(const TempDir& dir, LocalizeOptions* options) {
  options->poses_csv = dir.File("poses.csv");
  options->summary_json = dir.File("summary.json");
}

}  // namespace amloc::test
