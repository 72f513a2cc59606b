// `amloc entropy`: the expected entropy of reading each sensor of the rig once,
// from a saved belief, by a chosen method (optionally validated against the
// exhaustive sum), with the same tables `amloc model` exports.
#ifndef AMLOC_ENGINE_APP_ENTROPY_RUN_H_
#define AMLOC_ENGINE_APP_ENTROPY_RUN_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/entropy/entropy_scheduler.h"
#include "engine/world/world.h"

namespace amloc {

struct EntropyOptions {
  WorldOptions world;  // map, sensor, beam model, backend (the grid comes from the belief)
  std::string belief_path;
  std::string log_path;  // laser beam angles from this log's first scan (else 180 beams)
  EntropyRequest request;
  std::string json_path;
  // Which of `world`'s settings the user left to the belief's sidecar: those it
  // records (belief_model.h) are taken from it; the others must agree with it.
  struct FromBelief {
    bool sensor = true, beams = true, ranges = true, beam_model = true;
  } from_belief;
  // Whether {xy_res} or {angles} were given: they must then be the belief's grid.
  bool grid_given = false;
};

// What `amloc entropy` found: the report, the sensor it was computed for, and
// the backend's warnings (a Vulkan failure mid-computation).
struct EntropyRunResult {
  EntropyReport report;
  std::string sensor;
  std::vector<std::string> warnings;

  // Returns the report as JSON: `method`, `prior_entropy`, `sensors` [{`index`,
  // `expected_entropy`}], `best`, `time_ms`, `backend`, `validation` when asked,
  // `sensor`, `belief`, `map` and `warning` when there were any.
  nlohmann::json ToJson(const EntropyOptions& options) const;
};

// Returns the report and writes its JSON to options.json_path when set. Errors:
// unreadable map, belief or log; a belief whose grid differs from the map's at
// the belief's resolution, or from a given {xy_res} / {angles}; a sensor, beam
// count, range or beam model that differs from what the belief's sidecar records.
Result<EntropyRunResult> RunEntropy(const EntropyOptions& options);

// Returns the report as the JSON object described above (without the run's fields).
nlohmann::json EntropyReportJson(const EntropyReport& report);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_ENTROPY_RUN_H_
