#include "cli/validators.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace amloc::cli {
namespace {

// Returns a validator that parses the value as a number and accepts it when
// `ok` holds; otherwise it says the value must be `what`.
template <typename Accept>
CLI::Validator NumberCheck(const std::string& what, const std::string& type, const Accept& ok) {
  return CLI::Validator(
      [what, ok](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "must be a number, got '" + text + "'";
        if (!std::isfinite(value) || !ok(value)) return "must be " + what + ", got " + text;
        return "";
      },
      type);
}

// Returns `value` as short text: 1, 0.5, 36000.
std::string Short(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

}  // namespace

CLI::Validator Positive() {
  return NumberCheck("> 0", "POSITIVE", [](double v) { return v > 0; });
}

CLI::Validator NonNegative() {
  return NumberCheck(">= 0", "NONNEGATIVE", [](double v) { return v >= 0; });
}

CLI::Validator InRange(double low, double high) {
  const std::string range = "in [" + Short(low) + ", " + Short(high) + "]";
  return NumberCheck(range, range, [low, high](double v) { return v >= low && v <= high; });
}

}  // namespace amloc::cli
