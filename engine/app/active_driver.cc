#include "engine/app/active_driver.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "engine/app/navigate_figures.h"
#include "engine/sim/controllers.h"

namespace amloc {

ActiveDriver::ActiveDriver(const NavigateOptions& options, const NavWorld& world,
                           RobotSimulator& sim)
    : options_(options),
      world_(world),
      nav_(options.nav),
      sim_(sim),
      obstacles_(std::make_shared<SonarObstacleMemory>(
          sim.sonar_rig(), options.world.sonar.max_range, options.local.scans_kept,
          options.local.points_per_reading)),
      follower_(options.local.follower),
      rule_(options.replan, sim.odom()) {
  follower_.window.step_s = sim.config().step_s;
  nav_.criterion = options.policy == NavPolicy::kLookahead ? TargetCriterion::kInformationRate
                                                           : TargetCriterion::kEntropyPlusCost;
  validation_.samples_per_target = options.validation.samples;
}

void ActiveDriver::AddScan(const std::vector<double>& ranges) {
  obstacles_->AddScan(ranges, sim_.odom());
}

Status ActiveDriver::AfterScan(double now, const Belief& belief, double entropy,
                               const Pose2& truth_grid, const Pose2& estimate,
                               NavigateRecords& records) {
  const std::optional<ReplanReason> reason =
      rule_.Check(now, sim_.odom(), entropy, sim_.controller_finished());
  if (!reason) return {};
  const GridMap& grid_map = *world_.grid_map;
  const NavDecision d = DecideTarget(belief, grid_map, *world_.field, *world_.model,
                                     options_.world.noise, nav_, rule_.Stalls(now, sim_.odom()));
  ++decisions_;
  decision_ms_sum_ += d.total_ms;
  decision_ms_max_ = std::max(decision_ms_max_, d.total_ms);
  rule_.Decided(*reason, now, sim_.odom(), entropy);
  records.AddDecision(decisions_, now, *reason, d, entropy, truth_grid);
  if (options_.validate && d.found) {
    DecisionValidationParams params = options_.validation;
    params.seed = options_.seed * 1000003ull + static_cast<std::uint64_t>(decisions_);
    params.threads = options_.world.backend.threads;
    validation_.Add(decisions_, now,
                    ValidateDecision(d, belief, grid_map, world_.model, options_.world.noise,
                                     options_.nav.alpha, params));
  }
  if (!options_.figures_dir.empty() && decisions_ <= options_.figure_decisions) {
    Status written = WriteDecisionFigures(options_.figures_dir, decisions_, d, belief, grid_map,
                                          truth_grid, estimate, options_.figure_format);
    if (!written.ok()) return written;
  }
  Follow(d);
  return {};
}

void ActiveDriver::Follow(const NavDecision& d) {
  if (!d.found || d.path.empty()) {
    // Nowhere worth going: wander until the next re-plan.
    rule_.Follow(std::nullopt);
    sim_.SetVelocityFilter(true);
    sim_.SetController(
        MakeWanderController(options_.seed + static_cast<std::uint64_t>(decisions_)));
    return;
  }
  std::vector<Pose2> waypoints;
  for (std::size_t i = 1; i < d.path.size(); ++i) {
    const Pose2 local{d.targets.Ahead(d.path[i].ia), d.targets.Left(d.path[i].il), 0};
    waypoints.push_back(Compose(sim_.odom(), local));
  }
  rule_.Follow(waypoints.empty() ? std::nullopt : std::optional<Pose2>(waypoints.back()));
  sim_.SetVelocityFilter(false);
  sim_.SetController(MakeWindowPathController(std::move(waypoints), obstacles_, follower_));
}

}  // namespace amloc
