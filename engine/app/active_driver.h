// The active policy in a navigation run's closed loop: after each scan it asks
// the re-plan rule whether to decide again; a decision (eq. 9) sends the robot
// along the cost-optimal path with the dynamic window on the live sonar
// readings, or, when nowhere is worth going, wandering until the next one.
#ifndef AMLOC_ENGINE_APP_ACTIVE_DRIVER_H_
#define AMLOC_ENGINE_APP_ACTIVE_DRIVER_H_

#include <memory>
#include <vector>

#include "engine/app/navigate_records.h"
#include "engine/app/navigate_run.h"
#include "engine/app/validation_tally.h"
#include "engine/nav/replan_rule.h"
#include "engine/nav/window_controller.h"
#include "engine/sim/robot_simulator.h"

namespace amloc {

class ActiveDriver {
 public:
  // Drives `sim` in `world` as `options` say; both must outlive the driver.
  ActiveDriver(const NavigateOptions& options, const NavWorld& world, RobotSimulator& sim);

  // Adds the sonar readings `ranges` taken at the robot's odometry pose to the
  // dynamic window's obstacles.
  void AddScan(const std::vector<double>& ranges);
  // Decides again when the re-plan rule says so after the scan at `now`
  // (`belief` on the fine grid with entropy `entropy`, the true pose and the estimate
  // in the grid frame), recording the decision and picturing the first ones.
  Status AfterScan(double now, const Belief& belief, double entropy, const Pose2& truth_grid,
                   const Pose2& estimate, NavigateRecords& records);

  int decisions() const { return decisions_; }
  double decision_ms_sum() const { return decision_ms_sum_; }
  double decision_ms_max() const { return decision_ms_max_; }
  int stuck_replans() const { return rule_.stuck_replans(); }
  const ValidationTally& validation() const { return validation_; }

 private:
  // Has the simulator follow decision `d`'s path, or wander when it has none.
  void Follow(const NavDecision& d);

  const NavigateOptions& options_;
  const NavWorld& world_;
  NavParams nav_;  // options_.nav with the policy's criterion
  RobotSimulator& sim_;
  std::shared_ptr<SonarObstacleMemory> obstacles_;  // the dynamic window's view
  WindowFollowerParams follower_;
  ReplanRule rule_;
  ValidationTally validation_;
  int decisions_ = 0;
  double decision_ms_sum_ = 0;
  double decision_ms_max_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_ACTIVE_DRIVER_H_
