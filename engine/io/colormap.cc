#include "engine/io/colormap.h"

#include <algorithm>
#include <cmath>

namespace amloc {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Returns the sRGB byte of a linear-light component.
std::uint8_t Encode(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double v = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(255 * v));
}

// Returns the sRGB colour of CIE L*a*b* (D65 white).
Rgb FromLab(double l, double a, double b) {
  const auto f_inv = [](double f) {
    return f > 6.0 / 29 ? f * f * f : 3 * (6.0 / 29) * (6.0 / 29) * (f - 4.0 / 29);
  };
  const double fy = (l + 16) / 116;
  const double x = 0.95047 * f_inv(fy + a / 500), y = f_inv(fy), z = 1.08883 * f_inv(fy - b / 200);
  return Rgb{Encode(3.2406 * x - 1.5372 * y - 0.4986 * z),
             Encode(-0.9689 * x + 1.8758 * y + 0.0415 * z),
             Encode(0.0557 * x - 0.2040 * y + 1.0570 * z)};
}

}  // namespace

Rgb RampColor(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double lightness = 93 - 70 * t;
  const double hue = (95 - 215 * t) * kPi / 180;  // yellow → orange → magenta → violet
  const double chroma = 40 + 30 * std::sin(kPi * t);
  return FromLab(lightness, chroma * std::cos(hue), chroma * std::sin(hue));
}

}  // namespace amloc
