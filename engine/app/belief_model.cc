#include "engine/app/belief_model.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace amloc {
namespace {

// A beam-model parameter: its option field, its sidecar key (with its unit;
// version-1 sidecars used the field's name) and the member it sets.
struct BeamModelField {
  const char* field;
  const char* key;
  double BeamModelParams::*member;
};

std::vector<BeamModelField> BeamModelFields() {
  return {{"hit_sigma", "hit_sigma_m", &BeamModelParams::hit_sigma},
          {"short_lambda", "short_lambda_per_m", &BeamModelParams::short_lambda},
          {"weight_hit", "weight_hit", &BeamModelParams::weight_hit},
          {"weight_short", "weight_short", &BeamModelParams::weight_short},
          {"weight_max", "weight_max", &BeamModelParams::weight_max},
          {"weight_random", "weight_random", &BeamModelParams::weight_random}};
}

bool Same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a)); }

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

}  // namespace

nlohmann::json RecordModel(const SensorModel& model) {
  nlohmann::json mounts = nlohmann::json::array();
  for (const BeamMount& beam : model.rig.beams)
    mounts.push_back(RadiansToDegrees(beam.mount.theta));
  nlohmann::json beam_model = nlohmann::json::object();
  for (const BeamModelField& f : BeamModelFields())
    beam_model[f.key] = model.likelihood.params().*f.member;
  return {{"sensor", SensorKindName(model.rig.kind)},
          {"beams", model.rig.beams.size()},
          {"max_range_m", model.rig.binning.max_range},
          {"bin_width_m", model.rig.binning.bin_width},
          {"mounts_deg", mounts},
          {"beam_model", beam_model}};
}

Result<std::optional<RecordedModel>> ReadRecordedModel(const nlohmann::json& extra,
                                                       const std::string& sidecar) {
  if (!extra.is_object() || !extra.contains("model")) return std::optional<RecordedModel>();
  const nlohmann::json& m = extra["model"];
  auto number = [&](const nlohmann::json& object, const char* key,
                    const std::string& path) -> Result<double> {
    if (!object.is_object() || !object.contains(key) || !object[key].is_number())
      return MakeError(sidecar, 0, path + key, "must be a number");
    return object[key].get<double>();
  };
  RecordedModel recorded;
  if (!m.is_object() || !m.contains("sensor") || !m["sensor"].is_string())
    return MakeError(sidecar, 0, "extra.model.sensor", "must be \"sonar\" or \"laser\"");
  const std::string sensor = m["sensor"].get<std::string>();
  if (sensor != "sonar" && sensor != "laser")
    return MakeError(sidecar, 0, "extra.model.sensor",
                     "must be \"sonar\" or \"laser\", got " + sensor);
  recorded.sensor = sensor == "sonar" ? SensorKind::kSonar : SensorKind::kLaser;
  Result<double> beams = number(m, "beams", "extra.model.");
  if (!beams.ok()) return beams.error();
  recorded.beams = static_cast<int>(beams.value());
  for (auto [key, target] : {std::make_pair("max_range_m", &recorded.max_range_m),
                             std::make_pair("bin_width_m", &recorded.bin_width_m)}) {
    Result<double> value = number(m, key, "extra.model.");
    if (!value.ok()) return value.error();
    *target = value.value();
  }
  const nlohmann::json beam_model = m.value("beam_model", nlohmann::json());
  for (const BeamModelField& f : BeamModelFields()) {
    const bool version1 =
        beam_model.is_object() && !beam_model.contains(f.key) && beam_model.contains(f.field);
    Result<double> value =
        number(beam_model, version1 ? f.field : f.key, "extra.model.beam_model.");
    if (!value.ok()) return value.error();
    recorded.beam_model.*f.member = value.value();
  }
  return std::optional<RecordedModel>(recorded);
}

Status CheckSameModel(const RecordedModel& recorded, const SensorModel& used,
                      const std::string& sidecar) {
  auto differs = [&](const std::string& field, const std::string& now, const std::string& then) {
    return MakeError(sidecar, 0, field,
                     "this run computes with " + now + ", the belief was computed with " + then +
                         " (its sidecar's extra.model)");
  };
  if (used.rig.kind != recorded.sensor) {
    return differs("sensor", SensorKindName(used.rig.kind), SensorKindName(recorded.sensor));
  }
  if (static_cast<int>(used.rig.beams.size()) != recorded.beams) {
    return differs("beams", std::to_string(used.rig.beams.size()) + " beams",
                   std::to_string(recorded.beams) + " beams");
  }
  if (!Same(used.rig.binning.max_range, recorded.max_range_m)) {
    return differs(used.rig.kind == SensorKind::kSonar ? "sonar_max_range" : "laser_max_range",
                   Number(used.rig.binning.max_range) + " m maximum range",
                   Number(recorded.max_range_m) + " m");
  }
  if (!Same(used.rig.binning.bin_width, recorded.bin_width_m)) {
    return differs("range_bin", Number(used.rig.binning.bin_width) + " m range bins",
                   Number(recorded.bin_width_m) + " m");
  }
  for (const BeamModelField& f : BeamModelFields()) {
    if (!Same(used.likelihood.params().*f.member, recorded.beam_model.*f.member)) {
      return differs(f.field,
                     std::string(f.field) + " " + Number(used.likelihood.params().*f.member),
                     Number(recorded.beam_model.*f.member));
    }
  }
  return Status();
}

}  // namespace amloc
