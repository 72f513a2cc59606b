#include "tests/support/intel.h"

namespace amloc::test {

std::string IntelMapPath() { return AMLOC_INTEL_MAP; }

std::string IntelLogPath() { return AMLOC_INTEL_LOG; }

LocalizeOptions IntelLaserOptions(const std::string& log, double xy_res, int angles) {
  LocalizeOptions options;
  options.world.map_path = IntelMapPath();
  options.input.log_path = log;
  options.world.sensor = SensorKind::kLaser;
  options.world.laser.beams = 24;
  options.world.xy_res = xy_res;
  options.world.angles = angles;
  return options;
}

void WriteOutputsIn(const TempDir& dir, LocalizeOptions* options) {
  options->outputs.poses_csv = dir.File("poses.csv");
  options->outputs.summary_json = dir.File("summary.json");
}

}  // namespace amloc::test
