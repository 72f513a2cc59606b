#include "engine/app/json_file.h"

#include <fstream>
#include <sstream>

namespace amloc {

Result<nlohmann::json> ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return WithCode(MakeError(path, 0, "", "cannot open"), ErrorCode::kIo);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return MakeError(path, 0, "", "not valid JSON");
  if (!j.is_object()) return MakeError(path, 0, "", "must hold a JSON object");
  return j;
}

}  // namespace amloc
