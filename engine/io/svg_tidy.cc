#include "engine/io/svg_tidy.h"

#include <cctype>
#include <cstring>
#include <map>
#include <utility>

namespace amloc {
namespace {

constexpr const char* kNumbered[] = {"surface", "image"};
constexpr const char kUnsmoothed[] =
    "<image style=\"image-rendering:optimizeSpeed;image-rendering:pixelated\" ";

// Returns the length of the numbered id (one of kNumbered, then digits) at
// `svg[at]`, 0 if none starts there; sets `*prefix` to its name.
std::size_t NumberedIdAt(const std::string& svg, std::size_t at, std::string* prefix) {
  for (const char* name : kNumbered) {
    const std::size_t n = std::strlen(name);
    if (svg.compare(at, n, name) != 0) continue;
    std::size_t end = at + n;
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    if (end == at + n) continue;
    *prefix = name;
    return end - at;
  }
  return 0;
}

}  // namespace

std::string TidySvg(const std::string& svg) {
  std::map<std::string, std::string> renamed;  // old id → new id
  std::map<std::string, int> used;             // prefix → ids numbered so far
  std::string out;
  out.reserve(svg.size() + 1024);
  std::size_t at = 0;
  while (at < svg.size()) {
    // Ids appear as id="…" and are referred to as "#…" (base64 data holds no '"' or '#').
    const bool id = svg.compare(at, 4, "id=\"") == 0;
    const bool reference = svg[at] == '#';
    if (id || reference) {
      const std::size_t start = at + (id ? 4 : 1);
      std::string prefix;
      const std::size_t length = NumberedIdAt(svg, start, &prefix);
      if (length > 0) {
        const std::string old_id = svg.substr(start, length);
        auto [entry, fresh] = renamed.try_emplace(old_id);
        if (fresh) entry->second = prefix + std::to_string(++used[prefix]);
        out.append(svg, at, start - at);
        out += entry->second;
        at = start + length;
        continue;
      }
    }
    if (svg.compare(at, 7, "<image ") == 0) {
      out += kUnsmoothed;
      at += 7;
      continue;
    }
    out += svg[at++];
  }
  return out;
}

}  // namespace amloc
