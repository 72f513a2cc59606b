#include "engine/app/navigate_records.h"

#include <cstdarg>
#include <cstdio>
#include <utility>

#include "engine/io/atomic_file.h"

namespace amloc {
namespace {

std::string Fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof(buffer), format, args);
  va_end(args);
  return buffer;
}

}  // namespace

NavigateRecords::NavigateRecords()
    : path_csv_(
          "time_s,true_x_m,true_y_m,true_theta_deg,odom_x_m,odom_y_m,odom_theta_deg,est_x_m,"
          "est_y_m,est_theta_deg\n"),
      belief_csv_(
          "scan,time_s,entropy,est_x_m,est_y_m,est_theta_deg,error_xy_m,error_theta_deg,mass_"
          "near_truth,mode_mass\n"),
      decisions_csv_(
          "decision,time_s,reason,ahead_m,left_m,expected_entropy,cost,objective,prior_entropy,"
          "entropy_now,components,evaluated,chosen_by,stay_expected_entropy,rate,travel_s,"
          "then_ahead_m,then_left_m,fit_ms,occupancy_ms,cost_ms,entropy_ms,total_ms\n") {}

void NavigateRecords::AddScan(const ScanRecord& r) {
  const Pose2& t = r.truth;
  const Pose2& o = r.odom;
  const Pose2& e = r.estimate_world;
  path_csv_ += Fmt("%.2f,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f\n", r.time_s, t.x, t.y,
                   RadiansToDegrees(t.theta), o.x, o.y, RadiansToDegrees(o.theta), e.x, e.y,
                   RadiansToDegrees(e.theta));
  belief_csv_ +=
      Fmt("%d,%.2f,%.5f,%.4f,%.4f,%.2f,%.4f,%.2f,%.5f,%.5f\n", r.scan, r.time_s, r.entropy, e.x,
          e.y, RadiansToDegrees(e.theta), PositionDistance(r.estimate.pose, r.truth_grid),
          RadiansToDegrees(HeadingDistance(r.estimate.pose, r.truth_grid)), r.mass_near_truth,
          r.estimate.mode_mass);
  truth_path_.push_back({r.truth_grid.x, r.truth_grid.y});
  estimate_path_.push_back({r.estimate.pose.x, r.estimate.pose.y});
  mass_near_truth_.push_back(r.mass_near_truth);
}

void NavigateRecords::AddDecision(int decision, double time_s, ReplanReason reason,
                                  const NavDecision& d, double entropy, const Pose2& truth_grid) {
  if (d.found) {
    // The target lies ahead and left of where the robot truly is, as it drives there.
    const Pose2 target = Compose(truth_grid, Pose2{d.ahead, d.left, 0});
    targets_.push_back({{truth_grid.x, truth_grid.y}, {target.x, target.y}});
  }
  // The second target of a planned pair; empty when the target was chosen alone.
  const std::string then =
      d.then_planned ? Fmt("%.2f,%.2f", d.then_ahead, d.then_left) : std::string(",");
  decisions_csv_ += Fmt(
      "%d,%.2f,%s,%.2f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%zu,%d,%s,%.4f,%.4f,%.2f,%s,%.2f,%.2f,%.2f,"
      "%.2f,%.2f\n",
      decision, time_s, ReplanReasonName(reason).c_str(), d.ahead, d.left, d.best_expected_entropy,
      d.best_cost, d.best_objective, d.prior_entropy, entropy, d.mixture.size(), d.evaluated,
      TargetCriterionName(d.chosen_by).c_str(), d.stay_expected_entropy, d.best_rate,
      d.best_travel_s, then.c_str(), d.fit_ms, d.occupancy_ms, d.cost_ms, d.entropy_ms, d.total_ms);
}

Status NavigateRecords::WriteCsvs(const std::string& path_csv, const std::string& belief_csv,
                                  const std::string& decisions_csv) const {
  const std::pair<const std::string*, const std::string*> outputs[] = {
      {&path_csv, &path_csv_}, {&belief_csv, &belief_csv_}, {&decisions_csv, &decisions_csv_}};
  for (const auto& [path, text] : outputs) {
    if (path->empty()) continue;
    Status written = WriteTextFileAtomically(*path, *text);
    if (!written.ok()) return written;
  }
  return {};
}

}  // namespace amloc
