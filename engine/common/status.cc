#include "engine/common/status.h"

namespace amloc {

std::string Error::ToString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  if (!field.empty()) out += field + ": ";
  out += message;
  return out;
}

Error MakeError(std::string message) { return Error{"", 0, "", std::move(message)}; }

Error MakeError(std::string file, int line, std::string field, std::string message) {
  return Error{std::move(file), line, std::move(field), std::move(message)};
}

Error WithCode(Error error, ErrorCode code) {
  error.code = code;
  return error;
}

}  // namespace amloc
