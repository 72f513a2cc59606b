#include "engine/sensor/sensor_rig.h"

#include <cmath>

namespace amloc {

SensorRig MakeSonarRing(const SonarRingSpec& spec) {
  SensorRig rig;
  rig.kind = SensorKind::kSonar;
  rig.binning = RangeBinning{spec.bin_width, spec.max_range};
  for (int k = 0; k < spec.count; ++k) {
    const double angle = k * spec.spacing;
    rig.beams.push_back(BeamMount{
        Pose2{spec.radius * std::cos(angle), spec.radius * std::sin(angle), WrapAngle(angle)},
        spec.cone_width});
  }
  return rig;
}

Result<SensorRig> SonarRigFromRecord(const SonarRecord& record, const SonarRingSpec& spec) {
  if (record.sensor_poses.empty()) {
    return MakeError("", 0, "SONAR", "line has no sonar poses");
  }
  SensorRig rig;
  rig.kind = SensorKind::kSonar;
  rig.binning = RangeBinning{spec.bin_width, spec.max_range};
  const double cone = record.cone_angle > 0 ? record.cone_angle : spec.cone_width;
  for (const Pose2& pose : record.sensor_poses) rig.beams.push_back(BeamMount{pose, cone});
  return rig;
}

Result<SensorRig> LaserRigFromRecord(const LaserRecord& record, const LaserSpec& spec) {
  const int available = static_cast<int>(record.ranges.size());
  const int wanted = spec.beams <= 0 ? available : spec.beams;
  if (available == 0 || wanted > available) {
    return MakeError("", 0, "beams",
                     "asked for " + std::to_string(wanted) + " beams but the scan has " +
                         std::to_string(available));
  }
  if (!(record.angular_resolution > 0)) {
    return MakeError("", 0, "angular_resolution", "laser scan has no angular resolution");
  }
  SensorRig rig;
  rig.kind = SensorKind::kLaser;
  rig.binning = RangeBinning{spec.bin_width, spec.max_range};
  for (int i = 0; i < wanted; ++i) {
    // Centre each chosen beam in its share of the scan so the set is symmetric.
    const int index = static_cast<int>((i + 0.5) * available / wanted);
    const double angle = record.start_angle + index * record.angular_resolution;
    rig.scan_indices.push_back(index);
    rig.beams.push_back(BeamMount{Pose2{0, 0, WrapAngle(angle)}, 0.0});
  }
  return rig;
}

std::vector<double> ReadingsInRigOrder(const SensorRig& rig, const ScanEvent& scan) {
  std::vector<double> readings(rig.beams.size(), std::nan(""));
  for (std::size_t k = 0; k < rig.beams.size(); ++k) {
    const std::size_t index = rig.scan_indices.empty() ? k : rig.scan_indices[k];
    if (index < scan.ranges.size()) readings[k] = scan.ranges[index];
  }
  return readings;
}

Result<SensorRig> RigForScan(const ScanEvent& scan, const SonarRingSpec& sonar,
                             const LaserSpec& laser) {
  if (const auto* record = std::get_if<LaserRecord>(&scan.source)) {
    return LaserRigFromRecord(*record, laser);
  }
  const auto& record = std::get<SonarRecord>(scan.source);
  if (!record.sensor_poses.empty()) return SonarRigFromRecord(record, sonar);
  return MakeSonarRing(sonar);
}

}  // namespace amloc
