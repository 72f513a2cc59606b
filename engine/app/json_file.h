// Reading the JSON files the experiments write for themselves (shard manifests,
// per-run records), with errors that name the file and the field at fault.
#ifndef AMLOC_ENGINE_APP_JSON_FILE_H_
#define AMLOC_ENGINE_APP_JSON_FILE_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/common/status.h"

namespace amloc {

// Returns the JSON object in the file at `path`; an error says it cannot be
// opened, is not JSON or holds no object.
Result<nlohmann::json> ReadJsonFile(const std::string& path);

// Reads field `key` of `j` into `value`; an error names `file` and `key` when it
// is missing or not of type T.
template <typename T>
Status ReadField(const nlohmann::json& j, const std::string& key, const std::string& file,
                 T& value) {
  if (!j.contains(key)) return MakeError(file, 0, key, "missing");
  try {
    value = j[key].get<T>();
  } catch (const nlohmann::json::exception&) {
    return MakeError(file, 0, key, "has the wrong type");
  }
  return Status();
}

// Reads field `key` of `j`, a T or null, into `value` (empty for null); an error
// names `file` and `key` when it is missing or neither.
template <typename T>
Status ReadOptionalField(const nlohmann::json& j, const std::string& key, const std::string& file,
                         std::optional<T>& value) {
  if (j.contains(key) && j[key].is_null()) {
    value.reset();
    return Status();
  }
  T present{};
  Status read = ReadField(j, key, file, present);
  if (!read.ok()) return read;
  value = present;
  return Status();
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_JSON_FILE_H_
