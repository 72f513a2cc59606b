// Optional values in the JSON outputs: a number, or null when there is none.
#ifndef AMLOC_ENGINE_IO_JSON_OPTIONAL_H_
#define AMLOC_ENGINE_IO_JSON_OPTIONAL_H_

#include <nlohmann/json.hpp>
#include <optional>

namespace amloc {

// Returns `value` as JSON, or null when it is empty.
template <typename T>
nlohmann::json OrNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_IO_JSON_OPTIONAL_H_
