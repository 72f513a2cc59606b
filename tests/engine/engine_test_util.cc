#include "tests/engine/engine_test_util.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/reference_backend.h"

namespace amloc::test {

GridGeometry MakeGeometry(int nx, int ny, int ntheta, double xy_res, double origin_x,
                          double origin_y) {
  Result<GridGeometry> g = GridGeometry::Create(origin_x, origin_y, xy_res, nx, ny, ntheta);
  REQUIRE(g.ok());
  return g.value();
}

AlignedBuffer<std::uint8_t> AllFreeMask(const GridGeometry& g) {
  AlignedBuffer<std::uint8_t> mask(g.row_stride() * static_cast<std::size_t>(g.ny()));
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) mask[iy * g.row_stride() + ix] = 1;
  }
  return mask;
}

std::shared_ptr<const RangeTableSet> NoTables(const GridGeometry& g) {
  auto set = std::make_shared<RangeTableSet>();
  set->geometry = g;
  return set;
}

std::shared_ptr<const RangeTableSet> RandomTables(const GridGeometry& g,
                                                  const AlignedBuffer<std::uint8_t>& mask,
                                                  const RangeBinning& binning, int tables,
                                                  int beams, std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto set = std::make_shared<RangeTableSet>();
  set->geometry = g;
  set->binning = binning;
  const int bins = binning.num_bins();
  std::uniform_int_distribution<int> bin(0, bins - 1);
  for (int t = 0; t < tables; ++t) {
    RangeTable table;
    if (BytesPerBin(binning) == 2) {
      table.bins16 = AlignedBuffer<std::uint16_t>(g.padded_size());
    } else {
      table.bins8 = AlignedBuffer<std::uint8_t>(g.padded_size());
    }
    for (int it = 0; it < g.ntheta(); ++it) {
      for (int iy = 0; iy < g.ny(); ++iy) {
        for (int ix = 0; ix < g.nx(); ++ix) {
          if (mask[iy * g.row_stride() + ix] == 0) continue;
          const std::size_t at = g.Index(it, iy, ix);
          if (table.wide()) {
            table.bins16[at] = static_cast<std::uint16_t>(bin(rng));
          } else {
            table.bins8[at] = static_cast<std::uint8_t>(bin(rng));
          }
        }
      }
    }
    set->tables.push_back(std::move(table));
  }
  std::uniform_int_distribution<int> which(0, tables - 1), offset(0, g.ntheta() - 1);
  for (int k = 0; k < beams; ++k) {
    set->beam_table.push_back(which(rng));
    set->beam_offset.push_back(offset(rng));
  }
  return set;
}

AlignedBuffer<std::uint8_t> RandomMask(const GridGeometry& g, double free_fraction,
                                       std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  AlignedBuffer<std::uint8_t> mask(g.row_stride() * static_cast<std::size_t>(g.ny()));
  for (int iy = 0; iy < g.ny(); ++iy) {
    for (int ix = 0; ix < g.nx(); ++ix) mask[iy * g.row_stride() + ix] = u(rng) < free_fraction;
  }
  return mask;
}

Belief RandomBelief(const GridGeometry& g, const AlignedBuffer<std::uint8_t>& mask,
                    std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.01f, 1.0f);
  Belief b(g);
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (mask[iy * g.row_stride() + ix] == 0) continue;
        b.At(it, iy, ix) = u(rng);
        total += b.At(it, iy, ix);
      }
    }
  }
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) b.At(it, iy, ix) /= static_cast<float>(total);
    }
  }
  return b;
}

std::unique_ptr<ComputeBackend> MakeBackend(const std::string& name,
                                           std::shared_ptr<const RangeTableSet> tables,
                                           const AlignedBuffer<std::uint8_t>& mask) {
  if (name == "reference") return std::make_unique<ReferenceBackend>(std::move(tables), mask);
  if (name == "cpu1") return std::make_unique<CpuBackend>(std::move(tables), mask, 1);
  if (name == "cpu2") return std::make_unique<CpuBackend>(std::move(tables), mask, 2);
  FAIL("no backend " << name);
  return nullptr;
}

double MaxRelativeDifference(const Belief& a, const Belief& b) {
  const GridGeometry& g = a.geometry();
  REQUIRE(g.padded_size() == b.geometry().padded_size());
  double max_value = 0, max_diff = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        max_value = std::max(max_value, static_cast<double>(std::fabs(a.At(it, iy, ix))));
        max_diff =
            std::max(max_diff, std::fabs(static_cast<double>(a.At(it, iy, ix)) - b.At(it, iy, ix)));
      }
    }
  }
  return max_value > 0 ? max_diff / max_value : max_diff;
}

double Mass(const Belief& b) {
  const GridGeometry& g = b.geometry();
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) total += b.At(it, iy, ix);
    }
  }
  return total;
}

Moments ComputeMoments(const Belief& b, int theta_ref) {
  const GridGeometry& g = b.geometry();
  const int n = g.ntheta();
  double m = 0, sx = 0, sy = 0, st = 0, sxx = 0, syy = 0, stt = 0;
  for (int it = 0; it < n; ++it) {
    int dt = ((it - theta_ref) % n + n) % n;
    if (dt > n / 2) dt -= n;
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double w = b.At(it, iy, ix);
        m += w;
        sx += w * ix;
        sy += w * iy;
        st += w * dt;
        sxx += w * ix * ix;
        syy += w * iy * iy;
        stt += w * dt * dt;
      }
    }
  }
  Moments out;
  out.mean_x = sx / m;
  out.mean_y = sy / m;
  out.mean_t = st / m;
  out.var_x = sxx / m - out.mean_x * out.mean_x;
  out.var_y = syy / m - out.mean_y * out.mean_y;
  out.var_t = stt / m - out.mean_t * out.mean_t;
  return out;
}

std::shared_ptr<const OccupancyMap> MapFromRows(const std::vector<std::string>& rows,
                                                double resolution) {
  auto map = std::make_shared<OccupancyMap>();
  map->height = static_cast<int>(rows.size());
  map->width = static_cast<int>(rows[0].size());
  map->resolution = resolution;
  map->cells.resize(static_cast<std::size_t>(map->width) * map->height);
  for (int row = 0; row < map->height; ++row) {
    const std::string& s = rows[map->height - 1 - row];
    REQUIRE(static_cast<int>(s.size()) == map->width);
    for (int col = 0; col < map->width; ++col) {
      map->cells[static_cast<std::size_t>(row) * map->width + col] =
          s[col] == '.' ? CellState::kFree
                        : (s[col] == '#' ? CellState::kOccupied : CellState::kUnknown);
    }
  }
  map->source = "hand-made";
  return map;
}

GridMap MakeGridMap(std::shared_ptr<const OccupancyMap> map, double xy_res, int ntheta) {
  Result<GridMap> grid = BuildGridMap(std::move(map), xy_res, ntheta);
  if (!grid.ok()) FAIL(grid.error().ToString());
  return std::move(grid).value();
}

}  // namespace amloc::test
