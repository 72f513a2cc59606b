#include "engine/log/sensor_kind.h"

namespace amloc {

std::string SensorKindName(SensorKind kind) {
  return kind == SensorKind::kSonar ? "sonar" : "laser";
}

}  // namespace amloc
