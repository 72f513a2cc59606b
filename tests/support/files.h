// Whole files for tests: bytes (plain or gzip), lines, JSON and comma-separated rows.
#ifndef AMLOC_TESTS_SUPPORT_FILES_H_
#define AMLOC_TESTS_SUPPORT_FILES_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace amloc::test {

// Returns the bytes of the file at `path` (empty when it cannot be read).
std::string ReadBytes(const std::string& path);

// Replaces the contents of the file at `path` with `bytes`, as they are.
void WriteBytes(const std::string& path, const std::string& bytes);

// Writes `bytes` gzip-compressed to the file at `path` (fails the test on error).
void WriteGzip(const std::string& path, const std::string& bytes);

// Returns the lines of the text file at `path`, without their '\n'.
std::vector<std::string> ReadLines(const std::string& path);

// Writes `lines`, each ended by '\n', to the file at `path` and returns `path`.
std::string WriteLines(const std::string& path, const std::vector<std::string>& lines);

// Returns the JSON document in the file at `path` (fails the test when it is missing).
nlohmann::json ReadJson(const std::string& path);

// Writes `json` to the file at `path` with its `field` set to `value`, or removed
// where `value` is null: one fault of a sidecar.
void WriteJsonWithField(const std::string& path, nlohmann::json json, const std::string& field,
                        const nlohmann::json& value);

// Returns the fields of `line` between `separator`s; a trailing one ends an empty field.
std::vector<std::string> Split(const std::string& line, char separator = ',');

}  // namespace amloc::test

#endif  // AMLOC_TESTS_SUPPORT_FILES_H_
