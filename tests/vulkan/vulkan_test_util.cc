#include "tests/vulkan/vulkan_test_util.h"

#include <cmath>
#include <stdexcept>

#include "engine/sensor/sensor_rig.h"
#include "engine/vulkan/device.h"

namespace amloc::testing {

std::string VulkanSkipReason() {
  const Result<std::vector<vulkan::PhysicalDeviceInfo>> devices = vulkan::ListPhysicalDevices();
  if (!devices.ok()) return "SKIP: no Vulkan instance: " + devices.error().ToString();
  if (devices.value().empty()) {
    return "SKIP: no Vulkan device on this machine (install mesa-vulkan-drivers for lavapipe)";
  }
  return "";
}

SyntheticGrid MakeSyntheticGrid(int nx, int ny, int ntheta, int num_bins, int num_tables,
                                std::uint32_t seed) {
  SyntheticGrid grid;
  Result<GridGeometry> geometry = GridGeometry::Create(0.0, 0.0, 0.1, nx, ny, ntheta);
  if (!geometry.ok()) throw std::runtime_error(geometry.error().ToString());
  grid.geometry = geometry.value();
  const GridGeometry& g = grid.geometry;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  grid.free_mask = AlignedBuffer<std::uint8_t>(g.slice_stride());
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) grid.free_mask[iy * g.row_stride() + ix] = unit(rng) < 0.85;
  }
  auto tables = std::make_shared<RangeTableSet>();
  tables->geometry = g;
  tables->binning.bin_width = 0.1;
  tables->binning.max_range = 0.1 * (num_bins - 1);
  if (tables->binning.num_bins() != num_bins) throw std::logic_error("binning");
  std::uniform_int_distribution<int> bin(0, num_bins - 1);
  for (int t = 0; t < num_tables; ++t) {
    RangeTable table;
    if (num_bins > 256) {
      table.bins16 = AlignedBuffer<std::uint16_t>(g.padded_size());
    } else {
      table.bins8 = AlignedBuffer<std::uint8_t>(g.padded_size());
    }
    for (int it = 0; it < ntheta; ++it) {
      for (int iy = 0; iy < ny; ++iy) {
        for (int ix = 0; ix < nx; ++ix) {
          if (!grid.free_mask[iy * g.row_stride() + ix]) continue;
          const std::size_t at = g.Index(it, iy, ix);
          if (num_bins > 256) {
            table.bins16[at] = static_cast<std::uint16_t>(bin(rng));
          } else {
            table.bins8[at] = static_cast<std::uint8_t>(bin(rng));
          }
        }
      }
    }
    tables->tables.push_back(std::move(table));
  }
  grid.tables = tables;
  return grid;
}

namespace {

void NormalizeHost(Belief& belief) {
  const double total = TotalMass(belief);
  const float factor = static_cast<float>(1.0 / total);
  for (std::size_t i = 0; i < belief.geometry().padded_size(); ++i) belief.data()[i] *= factor;
}

bool IsFree(const SyntheticGrid& grid, int iy, int ix) {
  return grid.free_mask[iy * grid.geometry.row_stride() + ix] != 0;
}

}  // namespace

Belief RandomBelief(const SyntheticGrid& grid, std::uint32_t seed) {
  const GridGeometry& g = grid.geometry;
  Belief belief(g);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (IsFree(grid, iy, ix)) belief.At(it, iy, ix) = unit(rng);
      }
    }
  }
  NormalizeHost(belief);
  return belief;
}

Belief SparseBelief(const SyntheticGrid& grid, int cells, std::uint32_t seed) {
  const GridGeometry& g = grid.geometry;
  Belief belief(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, g.nx() - 1), y(0, g.ny() - 1), t(0, g.ntheta() - 1);
  std::uniform_real_distribution<float> unit(0.1f, 1.0f);
  for (int placed = 0; placed < cells;) {
    const int ix = x(rng), iy = y(rng), it = t(rng);
    if (!IsFree(grid, iy, ix)) continue;
    belief.At(it, iy, ix) = unit(rng);
    ++placed;
  }
  NormalizeHost(belief);
  return belief;
}

Belief BlobBelief(const SyntheticGrid& grid, double cx, double cy, double sigma_cells) {
  const GridGeometry& g = grid.geometry;
  Belief belief(g);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        if (!IsFree(grid, iy, ix)) continue;
        const double r2 = (ix - cx) * (ix - cx) + (iy - cy) * (iy - cy);
        belief.At(it, iy, ix) = static_cast<float>(
            std::exp(-0.5 * r2 / (sigma_cells * sigma_cells)) * (1.0 + 0.5 * std::cos(it)));
      }
    }
  }
  NormalizeHost(belief);
  return belief;
}

double Nmse(const Belief& a, const Belief& b) {
  const GridGeometry& g = b.geometry();
  double error = 0, norm = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double d = static_cast<double>(a.At(it, iy, ix)) - b.At(it, iy, ix);
        error += d * d;
        norm += static_cast<double>(b.At(it, iy, ix)) * b.At(it, iy, ix);
      }
    }
  }
  if (norm == 0) return error == 0 ? 0.0 : 1.0;
  return error / norm;
}

std::unique_ptr<vulkan::VulkanBackend> MakeVulkan(const SyntheticGrid& grid, bool float_partials,
                                                  bool profile) {
  vulkan::VulkanBackendOptions options;
  options.device.allow_cpu = true;
  options.force_float_partials = float_partials;
  options.profile = profile;
  Result<std::unique_ptr<vulkan::VulkanBackend>> backend =
      vulkan::VulkanBackend::Create(grid.tables, grid.free_mask, options);
  if (!backend.ok()) throw std::runtime_error(backend.error().ToString());
  return std::move(backend).value();
}

RoomWorld MakeRoomWorld(int ntheta) {
  auto map = std::make_shared<OccupancyMap>();
  map->width = 80;
  map->height = 60;
  map->resolution = 0.05;
  map->cells.assign(80 * 60, CellState::kFree);
  auto set = [&](int c0, int r0, int c1, int r1) {
    for (int r = r0; r < r1; ++r) {
      for (int c = c0; c < c1; ++c) map->cells[r * 80 + c] = CellState::kOccupied;
    }
  };
  set(0, 0, 80, 2);
  set(0, 58, 80, 60);
  set(0, 0, 2, 60);
  set(78, 0, 80, 60);
  set(20, 15, 30, 25);
  set(55, 35, 62, 50);
  Result<GridMap> built = BuildGridMap(map, 0.1, ntheta);
  if (!built.ok()) throw std::runtime_error(built.error().ToString());
  RoomWorld world;
  world.grid_map = std::make_shared<const GridMap>(std::move(built).value());
  world.model = std::make_shared<const SensorModel>(
      BuildSensorModel(*world.grid_map, MakeSonarRing(SonarRingSpec{}), BeamModelParams{}));
  return world;
}

std::vector<double> RoomReadings(const RoomWorld& world, const Pose2& truth) {
  const GridGeometry& g = world.grid_map->geometry;
  const int ix = g.ColumnOf(truth.x), iy = g.RowOf(truth.y), it = g.BinOf(truth.theta);
  const SensorRig& rig = world.model->rig;
  std::vector<double> ranges(rig.beams.size());
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    ranges[k] =
        rig.binning.BinCenter(world.model->tables->ExpectedBin(static_cast<int>(k), it, iy, ix));
  }
  return ranges;
}

}  // namespace amloc::testing
