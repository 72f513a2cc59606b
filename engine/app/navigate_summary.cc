#include "engine/app/navigate_summary.h"

namespace amloc {
namespace {

nlohmann::json PoseJson(const Pose2& p) {
  return {{"x_m", p.x}, {"y_m", p.y}, {"theta_deg", RadiansToDegrees(p.theta)}};
}

}  // namespace

nlohmann::json DecisionJson(const NavParams& nav) {
  const ScanEntropyParams& e = nav.entropy;
  return {{"alpha", nav.alpha},
          {"target_spacing_m", nav.target_spacing},
          {"target_reach_m", nav.target_reach},
          {"entropy_stride", nav.entropy_stride},
          {"components", nav.mixture.components},
          {"scan_information", NameOf(e.scan_information, kScanInformationNames)},
          {"scan_sigma_xy_m", e.scan_sigma_xy},
          {"scan_sigma_theta_deg", RadiansToDegrees(e.scan_sigma_theta)},
          {"unscented_points", e.unscented},
          {"occupancy_method", NameOf(nav.occupancy_method, kOccupancyMethodNames)},
          {"occupancy_cost_per_m", nav.cost.occupancy_cost_per_m},
          {"travel_cost_per_m", nav.cost.travel_cost_per_m},
          {"rate",
           {{"overhead_s", nav.rate.overhead_s},
            {"seconds_per_occupancy_cost", nav.rate.seconds_per_occupancy_cost},
            {"cruise_speed_m_s", nav.rate.cruise_speed},
            {"horizon", nav.rate.horizon}}}};
}

nlohmann::json NavigateSummary::ToJson() const {
  const NavigateFinal& f = final_state;
  nlohmann::json out = {
      {"policy", NavPolicyName(policy)},
      {"map", map},
      {"seed", seed},
      {"start", PoseJson(start)},
      {"budget_s", budget_s},
      {"success", success},
      {"success_rule",
       {{"mass", success_mass}, {"xy_m", tolerance.xy_m}, {"theta_deg", tolerance.theta_deg}}},
      {"time_s", time_s ? nlohmann::json(*time_s) : nlohmann::json(nullptr)},
      {"distance_m", distance_m},
      {"scans", scans},
      {"decisions", decisions},
      {"entropy_first_scan", entropy_first_scan},
      {"stuck_replans", stuck_replans},
      {"decision_ms_mean", decision_ms_mean},
      {"decision_ms_max", decision_ms_max},
      {"final",
       {{"time_s", f.time_s},
        {"entropy", f.entropy},
        {"mass_near_truth", f.mass_near_truth},
        {"estimate", PoseJson(f.estimate)},
        {"truth", PoseJson(f.truth)},
        {"error_xy_m", f.error_xy_m},
        {"error_theta_deg", f.error_theta_deg}}},
      {"sim",
       {{"distance_m", sim.distance_m},
        {"emergency_stops", sim.emergency_stops},
        {"min_clearance_m", sim.min_clearance_m}}},
      {"grid",
       {{"nx", grid.nx()},
        {"ny", grid.ny()},
        {"ntheta", grid.ntheta()},
        {"xy_res_m", grid.xy_res()}}},
      {"backend", backend},
      {"representation", representation},
  };
  if (!backend_warnings.empty()) out["backend_warnings"] = backend_warnings;
  if (validation) out["validation"] = validation->ToJson();
  out["decision"] = DecisionJson(decision);
  return out;
}

}  // namespace amloc
