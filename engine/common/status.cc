#include "engine/common/status.h"

#include <algorithm>
#include <cctype>

namespace amloc {

std::string ReplaceOptionNames(const std::string& message,
                               const std::function<std::string(const std::string&)>& show) {
  std::string out;
  std::size_t at = 0;
  while (at < message.size()) {
    const std::size_t open = message.find('{', at);
    if (open == std::string::npos) break;
    std::size_t close = open + 1;
    while (close < message.size() &&
           (std::islower(static_cast<unsigned char>(message[close])) || message[close] == '_')) {
      ++close;
    }
    out += message.substr(at, open - at);
    if (close < message.size() && message[close] == '}' && close > open + 1) {
      out += show(message.substr(open + 1, close - open - 1));
      at = close + 1;
    } else {
      out += '{';
      at = open + 1;
    }
  }
  return out + message.substr(std::min(at, message.size()));
}

std::string Error::ToString() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  if (!field.empty()) out += field + ": ";
  return out + Message();
}

std::string Error::Message() const {
  return ReplaceOptionNames(message, [](const std::string& name) { return name; });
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
