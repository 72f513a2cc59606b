// The two kinds of range sensor a log records and the filter models.
#ifndef AMLOC_ENGINE_LOG_SENSOR_KIND_H_
#define AMLOC_ENGINE_LOG_SENSOR_KIND_H_

#include <string>

namespace amloc {

enum class SensorKind { kSonar, kLaser };

// Returns "sonar" or "laser".
std::string SensorKindName(SensorKind kind);

}  // namespace amloc

#endif  // AMLOC_ENGINE_LOG_SENSOR_KIND_H_
