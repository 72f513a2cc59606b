#include "engine/sensor/range_table.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "engine/sensor/ray_cast.h"

namespace amloc {
namespace {

// Mounts within 0.1 mm and 1e-4 rad share a table: logs print sonar poses rounded,
// and that rounding must not split a ring into one table per sonar.
bool SameMount(const BeamMount& a, const BeamMount& b) {
  constexpr double kTolerance = 1e-4;
  return std::fabs(a.mount.x - b.mount.x) < kTolerance &&
         std::fabs(a.mount.y - b.mount.y) < kTolerance &&
         std::fabs(WrapAngle(a.mount.theta - b.mount.theta)) < kTolerance &&
         std::fabs(a.cone_width - b.cone_width) < kTolerance;
}

// Fills `table` (laid out over `window`) by casting, for every free cell of the
// window, the canonical beam at every heading; window cell (ix, iy) is grid cell
// (x0 + ix, y0 + iy).
void CastTable(const GridMap& grid_map, const GridGeometry& window, int x0, int y0,
               const RangeBinning& binning, RangeTable& table) {
  const GridGeometry& g = grid_map.geometry;
  const OccupancyMap& map = *grid_map.map;
  const BeamMount& beam = table.canonical_mount;
  const int n = g.ntheta();
  const double bin_width = g.theta_res();
  // Sub-rays per angle bin so that a cone is sampled at least every quarter cone.
  const int rays_per_bin =
      beam.cone_width > 0
          ? std::max(1, static_cast<int>(std::ceil(bin_width / (beam.cone_width / 4))))
          : 1;
  const double ray_step = bin_width / rays_per_bin;
  const int half_cone_rays =
      beam.cone_width > 0 ? static_cast<int>(std::floor(beam.cone_width / 2 / ray_step + 1e-9)) : 0;
  const int profile_size = n * rays_per_bin;
  const double max_range = binning.max_range;

  tbb::parallel_for(
      tbb::blocked_range<int>(0, window.ny(), 1), [&](const tbb::blocked_range<int>& rows) {
        std::vector<double> profile(profile_size);
        for (int iy = rows.begin(); iy != rows.end(); ++iy) {
          const double cy = g.CellCenterY(y0 + iy);
          for (int ix = 0; ix < window.nx(); ++ix) {
            if (!grid_map.IsFree(x0 + ix, y0 + iy)) continue;
            const double cx = g.CellCenterX(x0 + ix);
            for (int j = 0; j < profile_size; ++j) {
              const double heading = j * ray_step;
              const double c = std::cos(heading), s = std::sin(heading);
              const double ox = cx + c * beam.mount.x - s * beam.mount.y;
              const double oy = cy + s * beam.mount.x + c * beam.mount.y;
              profile[j] = CastRay(map, ox, oy, heading + beam.mount.theta, max_range);
            }
            for (int it = 0; it < n; ++it) {
              double range = max_range;
              for (int d = -half_cone_rays; d <= half_cone_rays; ++d) {
                const int j =
                    ((it * rays_per_bin + d) % profile_size + profile_size) % profile_size;
                range = std::min(range, profile[j]);
              }
              const int bin = binning.BinOf(range);
              const std::size_t index = window.Index(it, iy, ix);
              if (table.wide()) {
                table.bins16[index] = static_cast<std::uint16_t>(bin);
              } else {
                table.bins8[index] = static_cast<std::uint8_t>(bin);
              }
            }
          }
        }
      });
}

}  // namespace

RangeTableSet PlanRangeTables(const GridGeometry& g, const SensorRig& rig) {
  RangeTableSet set;
  set.geometry = g;
  set.binning = rig.binning;
  const int n = g.ntheta();
  for (const BeamMount& beam : rig.beams) {
    long offset = std::lround(beam.mount.theta / g.theta_res());
    const double back = -offset * g.theta_res();
    const double c = std::cos(back), s = std::sin(back);
    BeamMount canonical{
        Pose2{c * beam.mount.x - s * beam.mount.y, s * beam.mount.x + c * beam.mount.y,
              WrapAngle(beam.mount.theta + back)},
        beam.cone_width};
    offset = ((offset % n) + n) % n;
    int index = -1;
    for (std::size_t t = 0; t < set.tables.size(); ++t) {
      if (SameMount(set.tables[t].canonical_mount, canonical)) index = static_cast<int>(t);
    }
    if (index < 0) {
      RangeTable table;
      table.canonical_mount = canonical;
      set.tables.push_back(std::move(table));
      index = static_cast<int>(set.tables.size()) - 1;
    }
    set.beam_table.push_back(index);
    set.beam_offset.push_back(static_cast<int>(offset));
  }
  return set;
}

RangeTableSet BuildRangeTables(const GridMap& grid_map, const SensorRig& rig) {
  return BuildWindowRangeTables(grid_map, rig, grid_map.geometry, 0, 0);
}

RangeTableSet BuildWindowRangeTables(const GridMap& grid_map, const SensorRig& rig,
                                     const GridGeometry& window, int x0, int y0) {
  RangeTableSet set = PlanRangeTables(window, rig);
  const bool wide = rig.binning.num_bins() > 256;
  for (RangeTable& table : set.tables) {
    if (wide) {
      table.bins16 = AlignedBuffer<std::uint16_t>(window.padded_size());
    } else {
      table.bins8 = AlignedBuffer<std::uint8_t>(window.padded_size());
    }
    CastTable(grid_map, window, x0, y0, rig.binning, table);
  }
  return set;
}

}  // namespace amloc
