// What a belief file records of the model that computed it (the sidecar's
// extra.model), and the check that a later command uses the same: the sensor,
// its beams and ranges, and the beam model.
#ifndef AMLOC_ENGINE_APP_BELIEF_MODEL_H_
#define AMLOC_ENGINE_APP_BELIEF_MODEL_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/common/status.h"
#include "engine/filter/markov_filter.h"

namespace amloc {

struct RecordedModel {
  SensorKind sensor = SensorKind::kLaser;
  int beams = 0;
  double max_range_m = 0;
  double bin_width_m = 0;
  BeamModelParams beam_model;
};

// Returns the sidecar's record of `model`: {"sensor", "beams", "max_range_m",
// "bin_width_m", "mounts_deg", "beam_model": {"hit_sigma_m", "short_lambda_per_m",
// "weight_hit", "weight_short", "weight_max", "weight_random"}}.
nlohmann::json RecordModel(const SensorModel& model);

// Returns the model recorded in a sidecar's `extra` (nullopt when it records
// none); errors name `sidecar` and the field at fault.
Result<std::optional<RecordedModel>> ReadRecordedModel(const nlohmann::json& extra,
                                                       const std::string& sidecar);

// Returns an error naming the first field in which `used` (what this run computes
// with) differs from `recorded`, with both values; ok when they agree.
Status CheckSameModel(const RecordedModel& recorded, const SensorModel& used,
                      const std::string& sidecar);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_BELIEF_MODEL_H_
