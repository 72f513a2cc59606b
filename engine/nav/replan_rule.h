// When active navigation decides again (paper §3.3 leaves it open): the first
// time, when the target is reached, when the belief sharpened, periodically,
// and when the robot is stuck; and the targets it stalled on, which the next
// decisions avoid (NavStall).
#ifndef AMLOC_ENGINE_NAV_REPLAN_RULE_H_
#define AMLOC_ENGINE_NAV_REPLAN_RULE_H_

#include <optional>
#include <string>
#include <vector>

#include "engine/common/pose.h"
#include "engine/nav/active_navigator.h"

namespace amloc {

enum class ReplanReason { kFirst, kReached, kBelief, kPeriod, kStuck };

// Returns "first", "reached", "belief", "period" or "stuck" (the decisions CSV).
std::string ReplanReasonName(ReplanReason reason);

struct ReplanParams {
  double entropy_drop = 1.0;  // nats the entropy fell since the last decision
  double period_s = 20;       // at least this often
  double stuck_time_s = 6;    // seconds with less than progress_m of progress
  double progress_m = 0.15;
  // Every decision avoids the targets stalled on in the last stall_memory_s:
  // remembering only the latest let the robot alternate between two blocked targets.
  double stall_memory_s = 60;
};

// The re-plan state of one run: the last decision, the robot's progress since,
// and the stalled targets. Poses are odometry poses, times simulated seconds.
class ReplanRule {
 public:
  // Starts before any decision, with the robot at `odom` at time 0.
  ReplanRule(const ReplanParams& params, const Pose2& odom);

  // Returns why to decide again now, or nullopt: first, reached (the path is
  // done), belief (entropy fell by entropy_drop), period, or stuck (no progress
  // for stuck_time_s; only when nothing else fires). Tracks the progress, and on
  // stuck remembers the target being followed as stalled.
  std::optional<ReplanReason> Check(double now, const Pose2& odom, double entropy,
                                    bool path_finished);
  // Returns the targets stalled on within the last stall_memory_s, relative to
  // the robot at `odom`.
  std::vector<NavStall> Stalls(double now, const Pose2& odom) const;
  // Records a decision for `reason` taken at `now` (robot at `odom`, belief entropy `entropy`).
  void Decided(ReplanReason reason, double now, const Pose2& odom, double entropy);
  // Records the target the robot now drives to (odometry frame; nullopt: none).
  void Follow(std::optional<Pose2> target) { target_ = target; }

  // Returns how many decisions were taken because the robot was stuck.
  int stuck_replans() const { return stuck_replans_; }

 private:
  struct StalledTarget {
    Pose2 odom;
    double time_s = 0;
  };

  ReplanParams params_;
  bool planned_ = false;
  double plan_time_ = 0;
  double plan_entropy_ = 0;
  Pose2 progress_pose_;
  double progress_time_ = 0;
  std::optional<Pose2> target_;
  std::vector<StalledTarget> stalled_;
  int stuck_replans_ = 0;
};

}  // namespace amloc

#endif  // AMLOC_ENGINE_NAV_REPLAN_RULE_H_
