#include "engine/nav/replan_rule.h"

#include "engine/common/enum_names.h"

namespace amloc {

namespace {

constexpr EnumName<ReplanReason> kReplanReasonNames[] = {{ReplanReason::kFirst, "first"},
                                                         {ReplanReason::kReached, "reached"},
                                                         {ReplanReason::kBelief, "belief"},
                                                         {ReplanReason::kPeriod, "period"},
                                                         {ReplanReason::kStuck, "stuck"}};

}  // namespace

std::string ReplanReasonName(ReplanReason reason) { return NameOf(reason, kReplanReasonNames); }

ReplanRule::ReplanRule(const ReplanParams& params, const Pose2& odom)
    : params_(params), progress_pose_(odom) {}

std::optional<ReplanReason> ReplanRule::Check(double now, const Pose2& odom, double entropy,
                                              bool path_finished) {
  std::optional<ReplanReason> reason;
  if (!planned_) {
    reason = ReplanReason::kFirst;
  } else if (path_finished) {
    reason = ReplanReason::kReached;
  } else if (entropy < plan_entropy_ - params_.entropy_drop) {
    reason = ReplanReason::kBelief;
  } else if (now - plan_time_ >= params_.period_s) {
    reason = ReplanReason::kPeriod;
  }
  if (PositionDistance(odom, progress_pose_) > params_.progress_m) {
    progress_pose_ = odom;
    progress_time_ = now;
  } else if (!reason && now - progress_time_ >= params_.stuck_time_s) {
    reason = ReplanReason::kStuck;
    // The belief, and so the plan, has barely changed: the same target would
    // lead back into the same corner.
    if (target_) stalled_.push_back({*target_, now});
  }
  return reason;
}

std::vector<NavStall> ReplanRule::Stalls(double now, const Pose2& odom) const {
  std::vector<NavStall> stalls;
  for (const StalledTarget& s : stalled_) {
    if (now - s.time_s > params_.stall_memory_s) continue;
    const Pose2 target = Relative(odom, s.odom);
    stalls.push_back({target.x, target.y});
  }
  return stalls;
}

void ReplanRule::Decided(ReplanReason reason, double now, const Pose2& odom, double entropy) {
  planned_ = true;
  plan_time_ = now;
  plan_entropy_ = entropy;
  progress_pose_ = odom;
  progress_time_ = now;
  if (reason == ReplanReason::kStuck) ++stuck_replans_;
}

}  // namespace amloc
