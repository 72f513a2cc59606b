// `amloc model`: the sensor model of a map written out, so anyone can recompute a
// likelihood or an expected entropy independently.
#ifndef AMLOC_ENGINE_APP_MODEL_EXPORT_H_
#define AMLOC_ENGINE_APP_MODEL_EXPORT_H_

#include <nlohmann/json.hpp>
#include <string>

#include "engine/common/status.h"
#include "engine/filter/markov_filter.h"

namespace amloc {

// Writes into `out_dir`: D.npy (uint8 or uint16 bins; shape (n_θ, n_y, n_x) when all
// sensors share one table — sensor k at (θ, y, x) reads D[(θ + o_k) mod n_θ][y][x] —
// else (n_sensors, n_θ, n_y, n_x) with each sensor's offset already applied), M.npy
// (float32 |S| × |D|, M[s][d] = P(s | d)) and model.json (geometry, bin edges,
// sensor_offsets_bins, mounts, parameters). Returns the JSON written.
Result<nlohmann::json> ExportSensorModel(const GridMap& grid_map, const SensorModel& model,
                                         const std::string& map_file, const std::string& out_dir);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_MODEL_EXPORT_H_
