// Where the range beams sit on the robot: a sonar ring or the chosen beams of a
// laser, each a mount pose in the robot frame plus an opening angle.
#ifndef AMLOC_ENGINE_SENSOR_SENSOR_RIG_H_
#define AMLOC_ENGINE_SENSOR_SENSOR_RIG_H_

#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/log/log_record.h"
#include "engine/log/scan_assembler.h"
#include "engine/log/sensor_kind.h"
#include "engine/sensor/range_binning.h"

namespace amloc {

// One range beam: its origin and axis in the robot frame, and its cone's full
// opening angle (0 for a laser ray; a sonar reads the nearest obstacle in the cone).
struct BeamMount {
  Pose2 mount;
  double cone_width = 0;
};

struct SensorRig {
  SensorKind kind = SensorKind::kSonar;
  std::vector<BeamMount> beams;
  RangeBinning binning;
  // For a laser: which beams of the log's scan are used, in order (empty for sonar).
  std::vector<int> scan_indices;
};

// Parameters of the default sonar ring (the B21's).
struct SonarRingSpec {
  int count = 24;
  double spacing = DegreesToRadians(15.0);
  double radius = 0.25;  // metres from the robot centre, beams point radially outward
  double cone_width = DegreesToRadians(15.0);
  double max_range = 6.5;
  // 63 range bins of 10.3 cm plus the max-range bin: |S| = |D| = 64, so one
  // reading's likelihood row fits two AVX-512 registers in the lookup kernel.
  double bin_width = 6.5 / 63;
};

// Returns the ring described by `spec`.
SensorRig MakeSonarRing(const SonarRingSpec& spec);

// Returns a rig with the sonar poses and cone of a log's SONAR line (ranges binned
// as `spec` says), or an error when the line has no sonar.
Result<SensorRig> SonarRigFromRecord(const SonarRecord& record, const SonarRingSpec& spec);

// Parameters of a laser rig taken from a scan.
struct LaserSpec {
  int beams = 24;           // evenly spaced beams taken out of the scan; 0 = all
  double max_range = 20.0;  // readings beyond are no-readings
  double bin_width = 0.1;
};

// Returns `spec.beams` evenly spaced beams of the scan `record`, mounted at the
// laser's origin (the filter then tracks the laser's pose); an error when the scan
// has fewer beams than asked or no angular resolution.
Result<SensorRig> LaserRigFromRecord(const LaserRecord& record, const LaserSpec& spec);

// Returns the rig that reads `scan`: its laser's, its sonars' as the message
// places them, or the ring of `sonar` when the message gives no poses.
Result<SensorRig> RigForScan(const ScanEvent& scan, const SonarRingSpec& sonar,
                             const LaserSpec& laser);

// Returns the readings of `scan` in the rig's sensor order (NaN where missing).
std::vector<double> ReadingsInRigOrder(const SensorRig& rig, const ScanEvent& scan);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SENSOR_SENSOR_RIG_H_
