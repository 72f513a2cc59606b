// The rows a navigation run records as it goes: the path CSV (truth, odometry
// and estimate per scan), the belief CSV (entropy, error and mass near the
// truth per scan), the decisions CSV, and the grid-frame paths the path
// picture draws.
#ifndef AMLOC_ENGINE_APP_NAVIGATE_RECORDS_H_
#define AMLOC_ENGINE_APP_NAVIGATE_RECORDS_H_

#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/filter/pose_estimate.h"
#include "engine/nav/active_navigator.h"
#include "engine/nav/nav_pictures.h"
#include "engine/nav/replan_rule.h"

namespace amloc {

// The state of the run at one scan.
struct ScanRecord {
  int scan = 0;  // 1-based
  double time_s = 0;
  Pose2 truth;       // world
  Pose2 odom;        // odometry frame
  Pose2 truth_grid;  // grid frame
  Pose2 estimate_world;
  PoseEstimate estimate{};  // grid frame
  double entropy = 0;
  double mass_near_truth = 0;
};

class NavigateRecords {
 public:
  NavigateRecords();

  // Adds the path and belief rows of one scan.
  void AddScan(const ScanRecord& scan);
  // Adds the row of decision number `decision` taken at `time_s` for `reason`
  // with the robot at `truth_grid` and the belief's entropy `entropy`.
  void AddDecision(int decision, double time_s, ReplanReason reason, const NavDecision& d,
                   double entropy, const Pose2& truth_grid);
  // Writes each CSV whose path is not empty (atomically).
  Status WriteCsvs(const std::string& path_csv, const std::string& belief_csv,
                   const std::string& decisions_csv) const;

  const std::vector<PathPoint>& truth_path() const { return truth_path_; }
  const std::vector<PathPoint>& estimate_path() const { return estimate_path_; }
  // Per scan: the belief mass near the truth (the success test's).
  const std::vector<double>& mass_near_truth() const { return mass_near_truth_; }
  // Per decision: where the robot was and the target it chose.
  const std::vector<NavTargetMark>& targets() const { return targets_; }

 private:
  std::string path_csv_;
  std::string belief_csv_;
  std::string decisions_csv_;
  std::vector<PathPoint> truth_path_, estimate_path_;  // grid frame
  std::vector<double> mass_near_truth_;
  std::vector<NavTargetMark> targets_;  // grid frame
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAVIGATE_RECORDS_H_
