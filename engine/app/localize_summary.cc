#include "engine/app/localize_summary.h"

#include "engine/io/json_optional.h"

namespace amloc {

nlohmann::json LocalizeSummary::ErrorFinalJson() const {
  if (!error_final || !error_final->xy_m) return nullptr;
  return {{"xy_m", *error_final->xy_m}, {"theta_deg", *error_final->theta_deg}};
}

nlohmann::json LocalizeSummary::ToJson() const {
  nlohmann::json json;
  json["complete"] = complete;
  if (!stopped.empty()) json["stopped"] = stopped;
  json["steps"] = steps;
  json["final"] = {{"x_m", final_pose.x},
                   {"y_m", final_pose.y},
                   {"theta_rad", final_pose.theta},
                   {"entropy", final_entropy}};
  json["first_within_step"] = OrNull(metrics.first_within_step);
  json["fraction_within_after_first"] = OrNull(metrics.fraction_within_after_first);
  json["converged_step"] = OrNull(metrics.converged_step);
  json["median_error_xy_m"] = OrNull(metrics.median_error_xy_m);
  json["error_final"] = ErrorFinalJson();
  json["mode"] = {{"mass_threshold", mode.mass_threshold},
                  {"first_collapsed_step", OrNull(mode.first_collapsed_step)},
                  {"fraction_collapsed_after_first", OrNull(mode.fraction_collapsed_after_first)}};
  json["tolerance"] = {{"xy_m", tolerance.xy_m}, {"theta_deg", tolerance.theta_deg}};
  json["timing"] = {{"total_s", timing.total_s},
                    {"model_s", timing.model_s},
                    {"per_update_ms", timing.per_update_ms}};
  json["grid"] = {{"nx", grid.nx},         {"ny", grid.ny},
                  {"ntheta", grid.ntheta}, {"xy_res_m", grid.xy_res},
                  {"cells", grid.cells},   {"free_xy_cells", grid.free_xy_cells}};
  json["representation"] = {{"name", representation.name}};
  if (representation.name == "adaptive") {
    json["representation"].update({{"coarse_xy_res_m", representation.coarse_xy_res_m},
                                   {"coarse_angles", representation.coarse_angles},
                                   {"handoffs", representation.handoffs},
                                   {"respreads", representation.respreads},
                                   {"peak_tiles", representation.peak_tiles},
                                   {"tiles_cast", representation.tiles_cast}});
  }
  json["backend"] = backend;
  json["simd_target"] = simd_target;
  json["sensor"] = {{"kind", sensor.kind},
                    {"beams", sensor.beams},
                    {"range_tables", sensor.range_tables},
                    {"max_range_m", sensor.max_range},
                    {"bins", sensor.bins}};
  json["readings"] = {{"used", readings.used},
                      {"not_finite", readings.not_finite},
                      {"non_positive", readings.non_positive},
                      {"beyond_max", readings.beyond_max}};
  json["log"] = {{"file", log.file},
                 {"lines", log.stats.lines},
                 {"records", log.stats.records},
                 {"malformed_lines", log.stats.malformed},
                 {"first_malformed_lines", log.first_malformed_lines},
                 {"skipped_by_type", log.stats.skipped_by_type},
                 {"other_sensor_scans", log.other_sensor_scans},
                 {"timestamps_backwards", log.timestamps_backwards}};
  if (log.link) {
    json["log"]["reconnects"] = log.link->reconnects;
    json["log"]["reconnect_gap_s"] = log.link->gap_s;
  }
  json["resets"] = resets;
  json["recovery"] = recovery;
  json["active_sensing"] = {{"policy", active_sensing.policy},
                            {"method", active_sensing.method},
                            {"seed", active_sensing.seed}};
  json["peak_rss_mb"] = peak_rss_mb;
  json["map"] = map;
  return json;
}

}  // namespace amloc
