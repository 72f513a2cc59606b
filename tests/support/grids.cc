#include "tests/support/grids.h"

#include <catch2/catch.hpp>
#include <random>
#include <utility>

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

}  // namespace amloc::test
