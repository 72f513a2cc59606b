// The path figure of a navigation run: the true path, the estimate only once the
// belief had localized (no line from a mirror-image pose), and the numbered targets.
#include "engine/nav/nav_pictures.h"

#include <catch2/catch.hpp>
#include <limits>
#include <vector>

#include "engine/io/colormap.h"
#include "tests/support/worlds.h"

namespace amloc {
namespace {

constexpr Rgb kTruthGreen{0, 170, 0};
constexpr Rgb kEstimateRed{220, 0, 0};
constexpr Rgb kTargetBlue{0, 0, 220};

// Counts the pixels of colour `c` below the legend's row (y ≥ 35) whose column lies in [x0, x1).
int CountIn(const RgbImage& image, Rgb c, int x0, int x1) {
  int n = 0;
  for (int y = 35; y < image.height(); ++y) {
    for (int x = x0; x < x1 && x < image.width(); ++x) n += image.Get(x, y) == c;
  }
  return n;
}

TEST_CASE("the path figure draws the estimate only from the scan it had localized") {
  // An empty 10 m × 4 m room at 0.1 m.
  const GridMap map = test::MakeGridMap(
      test::MapFromPixels(
          100, 40, 0.1,
          [](int c, int r) { return c == 0 || r == 0 || c == 99 || r == 39 ? '#' : '.'; }),
      0.1, 8);
  std::vector<PathPoint> truth, estimate;
  for (int i = 0; i <= 20; ++i) {
    truth.push_back({1.0 + 0.2 * i, 1.0});
    // The mirror-image mode first (the far right), then on the truth from scan 10.
    estimate.push_back(i < 10 ? PathPoint{9.0 - 0.2 * i, 3.0} : PathPoint{1.0 + 0.2 * i, 1.2});
  }
  const std::vector<NavTargetMark> targets = {{{1.0, 1.0}, {3.0, 2.0}}, {{3.0, 1.0}, {5.0, 2.0}}};
  const RgbImage localized = RenderPathOnMap(map, truth, estimate, 10, targets).Rasterize();
  const RgbImage never = RenderPathOnMap(map, truth, estimate, std::nullopt, targets).Rasterize();
  CHECK(localized.width() > 800);  // the 10 m side near 800 px, plus the axes
  const int w = localized.width();
  // The map area starts ~50 px from the left at 8 px per cell: x = 6 m is beyond 530 px.
  const int six_m = 50 + 60 * 8;
  CHECK(CountIn(localized, kTruthGreen, 0, w) > 200);
  CHECK(CountIn(never, kEstimateRed, 0, w) == 0);
  // Localized from scan 10: the red line runs from x = 3 m to 5 m and never right of
  // 6 m, where the mirror-image mode was.
  CHECK(CountIn(localized, kEstimateRed, 0, six_m) > 100);
  CHECK(CountIn(localized, kEstimateRed, six_m, w) == 0);
  CHECK(CountIn(localized, kTargetBlue, 0, w) > 2 * 100);  // two numbered discs
}

TEST_CASE("a decision field is drawn in the robot frame on the ramp, ahead up") {
  NavDecision d;
  d.targets = TargetGrid(0.2, 2.0);  // 21 × 21 points
  const TargetGrid& t = d.targets;
  std::vector<float> values(t.size());
  for (int il = 0; il < t.n(); ++il) {
    for (int ia = 0; ia < t.n(); ++ia) values[t.Index(ia, il)] = static_cast<float>(ia);
  }
  values[t.Index(t.center(), t.n() - 1)] = std::numeric_limits<float>::quiet_NaN();
  const RgbImage image = RenderTargetField(d, values, false, "ahead index").Rasterize();
  // Find the field by its colours: the ramp's darkest where the targets lie
  // farthest ahead (the top row), its palest nearest behind (the bottom row). The
  // colorbar, ~80 px from the right edge and beyond, is left out.
  int dark = 0, pale = 0, missing = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width() - 90; ++x) {
      const Rgb c = image.Get(x, y);
      if (c == RampColor(1)) dark = dark == 0 ? y : dark;  // the first row holding it
      if (c == RampColor(0)) pale = y;                     // the last row holding it
      missing += c == Rgb{215, 222, 232};
    }
  }
  REQUIRE(dark > 0);
  CHECK(pale > dark + 60);  // 21 rows of 4 px between them
  CHECK(missing >= 16);     // the one target without a value, 4 × 4 px, left of the robot
  CHECK(CountIn(image, kEstimateRed, 0, image.width()) > 30);  // the robot's ring
}

}  // namespace
}  // namespace amloc
