// Enumerations spelled as words in options and outputs: one table per enum serves
// both directions, so a name and its parser cannot drift apart.
#ifndef AMLOC_ENGINE_COMMON_ENUM_NAMES_H_
#define AMLOC_ENGINE_COMMON_ENUM_NAMES_H_

#include <cstddef>
#include <string>

#include "engine/common/status.h"

namespace amloc {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// Returns the name of `value` in `names`, or "?" when the table lacks it.
template <typename Enum, std::size_t N>
const char* NameOf(Enum value, const EnumName<Enum> (&names)[N]) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return "?";
}

// Returns the value named `text` in `names`; an error naming `field` lists the names.
template <typename Enum, std::size_t N>
Result<Enum> ParseName(const std::string& text, const EnumName<Enum> (&names)[N],
                       const std::string& field) {
  for (const EnumName<Enum>& entry : names) {
    if (text == entry.name) return entry.value;
  }
  std::string expected;
  for (std::size_t i = 0; i < N; ++i) {
    expected += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i].name);
  }
  return MakeError("", 0, field, "expected " + expected + ", got '" + text + "'");
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_COMMON_ENUM_NAMES_H_
