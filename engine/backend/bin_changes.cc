#include "engine/backend/bin_changes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>

#include "kernels/histogram_kernels.h"

namespace amloc {
namespace {

// The lists of one block, before the blocks are joined.
struct BlockChanges {
  std::vector<std::uint32_t> group_counts, cell_counts;  // per slice
  std::vector<BinChanges::Group> groups;                 // ends relative to the block
  std::vector<std::uint32_t> cells;
};

// Appends the changes of one slice, grouped by the bin they add to or take from.
void AddSliceGroups(const std::vector<std::array<std::uint32_t, 3>>& changes, int bins,
                    BlockChanges& block, int alpha) {
  std::vector<std::vector<std::uint32_t>> plus(bins), minus(bins);
  for (const auto& [cell, from, to] : changes) {
    plus[from].push_back(cell);
    minus[to].push_back(cell);
  }
  const std::size_t groups_before = block.groups.size(), cells_before = block.cells.size();
  for (int sign : {1, -1}) {
    for (int d = 0; d < bins; ++d) {
      const std::vector<std::uint32_t>& list = sign > 0 ? plus[d] : minus[d];
      if (list.empty()) continue;
      block.cells.insert(block.cells.end(), list.begin(), list.end());
      block.groups.push_back({static_cast<std::uint32_t>(block.cells.size()),
                              static_cast<std::uint16_t>(d), static_cast<std::int16_t>(sign)});
    }
  }
  block.group_counts[alpha] = static_cast<std::uint32_t>(block.groups.size() - groups_before);
  block.cell_counts[alpha] = static_cast<std::uint32_t>(block.cells.size() - cells_before);
}

BlockChanges FindInBlock(const RangeTable& table, const GridGeometry& geometry, int first_row,
                         int rows, int bins) {
  const int n = geometry.ntheta();
  const std::size_t cells = static_cast<std::size_t>(rows) * geometry.row_stride();
  BlockChanges block;
  block.group_counts.assign(n, 0);
  block.cell_counts.assign(n, 0);
  std::vector<std::array<std::uint32_t, 3>> changes;  // cell, from, to
  for (int alpha = 0; alpha < n; ++alpha) {
    const std::size_t now = geometry.Index(alpha, first_row, 0);
    const std::size_t before = geometry.Index((alpha + n - 1) % n, first_row, 0);
    changes.clear();
    for (std::size_t i = 0; i < cells; ++i) {
      const int from = table.BinAt(before + i), to = table.BinAt(now + i);
      if (from != to) {
        changes.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(from),
                           static_cast<std::uint32_t>(to)});
      }
    }
    AddSliceGroups(changes, bins, block, alpha);
  }
  return block;
}

}  // namespace

BinChanges FindBinChanges(const RangeTable& table, const GridGeometry& geometry, int block_rows,
                          int num_bins) {
  BinChanges changes;
  changes.block_rows = block_rows;
  changes.blocks = (geometry.ny() + block_rows - 1) / block_rows;
  changes.ntheta = geometry.ntheta();
  changes.block_stride = static_cast<std::size_t>(block_rows) * geometry.row_stride();
  std::vector<BlockChanges> blocks(changes.blocks);
  tbb::parallel_for(0, changes.blocks, [&](int b) {
    const int first = b * block_rows;
    blocks[b] =
        FindInBlock(table, geometry, first, std::min(block_rows, geometry.ny() - first), num_bins);
  });
  const std::size_t lists = static_cast<std::size_t>(changes.blocks) * changes.ntheta;
  changes.group_starts.reserve(lists + 1);
  changes.cell_starts.reserve(lists + 1);
  changes.group_starts.push_back(0);
  changes.cell_starts.push_back(0);
  for (BlockChanges& block : blocks) {
    const auto cells_before = static_cast<std::uint32_t>(changes.cells.size());
    for (int alpha = 0; alpha < changes.ntheta; ++alpha) {
      changes.group_starts.push_back(changes.group_starts.back() + block.group_counts[alpha]);
      changes.cell_starts.push_back(changes.cell_starts.back() + block.cell_counts[alpha]);
    }
    for (BinChanges::Group group : block.groups) {
      group.end += cells_before;
      changes.groups.push_back(group);
    }
    changes.cells.insert(changes.cells.end(), block.cells.begin(), block.cells.end());
    block = BlockChanges{};
  }
  return changes;
}

void AddBlockHistograms(const BinChanges& changes, int b, const RangeTable& table,
                        const GridGeometry& geometry, const float* belief,
                        const std::vector<SliceRows>& rows, const std::vector<int>& offsets,
                        int num_bins, double* prefix, double* hist) {
  const int n = geometry.ntheta();
  const std::size_t stride = geometry.row_stride();
  const int first_row = b * changes.block_rows;
  const int last_row = std::min(geometry.ny(), first_row + changes.block_rows) - 1;
  const std::size_t cells = static_cast<std::size_t>(last_row - first_row + 1) * stride;
  std::fill(prefix, prefix + cells, 0.0);
  const std::uint32_t* cells_of = changes.cells.data();
  for (int beta = 0; beta < n; ++beta) {
    // prefix = P(β) here: the changes at table slice α = β + o_k read it.
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const std::size_t list = changes.ListOf(b, (beta + offsets[k]) % n);
      double* h = hist + k * num_bins;
      const std::uint32_t* c = cells_of + changes.cell_starts[list];
      const BinChanges::Group* group = changes.groups.data() + changes.group_starts[list];
      const BinChanges::Group* last_group = changes.groups.data() + changes.group_starts[list + 1];
      for (; group != last_group; ++group) {
        const std::uint32_t* end = cells_of + group->end;
        // Two chains: most groups are short, and the loads hit L1.
        double s0 = 0, s1 = 0;
        for (; end - c >= 2; c += 2) {
          s0 += prefix[c[0]];
          s1 += prefix[c[1]];
        }
        if (c != end) s0 += prefix[*c++];
        h[group->bin] += group->sign * (s0 + s1);
      }
    }
    const int r0 = std::max(first_row, rows[beta].first);
    const int r1 = std::min(last_row, rows[beta].last);
    if (r0 > r1) continue;
    const float* bel = belief + geometry.Index(beta, r0, 0);
    double* p = prefix + static_cast<std::size_t>(r0 - first_row) * stride;
    const std::size_t count = static_cast<std::size_t>(r1 - r0 + 1) * stride;
    kernels::AccumulateAsDouble(bel, count, p);
  }
  // prefix is now each cell's column mass: the run through β = n − 1, that is
  // table slice o_k − 1, wraps (or ends at β = n, where P(0) = 0 was read).
  for (std::size_t i = 0; i < cells; ++i) {
    if (prefix[i] == 0) continue;
    const std::size_t at = geometry.Index(0, first_row, 0) + i;
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const int slice = (offsets[k] + n - 1) % n;
      hist[k * num_bins + table.BinAt(at + slice * geometry.slice_stride())] += prefix[i];
    }
  }
}

int RingStep(const std::vector<int>& offsets, int n) {
  const int sensors = static_cast<int>(offsets.size());
  if (sensors < 2 || n % sensors != 0) return 0;
  const int step = n / sensors;
  for (int k = 0; k < sensors; ++k) {
    if (((offsets[k] - offsets[0] - k * step) % n + n) % n != 0) return 0;
  }
  return step;
}

void AddRowHistogramsOfRing(const BinChanges& changes, int b, const RangeTable& table,
                            const GridGeometry& geometry, const float* belief,
                            const std::vector<SliceRows>& rows, const std::vector<int>& offsets,
                            int step, int num_bins, double* prefix, double* ring, double* hist) {
  const int n = geometry.ntheta();
  const std::size_t sensors = offsets.size(), cells = geometry.row_stride();
  const std::size_t bins = static_cast<std::size_t>(num_bins);
  // column[c] = P(β) while β advances; the store keeps it at [β mod step][c][β / step].
  double* column = prefix + static_cast<std::size_t>(n) * cells;
  std::fill(column, column + cells, 0.0);
  bool any = false;
  for (int beta = 0; beta < n; ++beta) {
    double* store = prefix + static_cast<std::size_t>(beta % step) * cells * sensors + beta / step;
    for (std::size_t c = 0; c < cells; ++c) store[c * sensors] = column[c];
    if (rows[beta].first > b || rows[beta].last < b) continue;
    kernels::AccumulateAsDouble(belief + geometry.Index(beta, b, 0), cells, column);
    any = true;
  }
  if (!any) return;  // no mass in this row
  for (std::size_t j0 = 0; j0 < sensors; ++j0) {
    // ring[d · K + j]: the groups of bin d summed at P(r + step·j), for the lists
    // read at β0 = r + step·j0 by sensor 0, that is at β0 − step·k by sensor k.
    std::fill(ring, ring + bins * sensors, 0.0);
    for (int r = 0; r < step; ++r) {
      const int beta0 = r + step * static_cast<int>(j0);
      const std::size_t list = changes.ListOf(b, ((beta0 + offsets[0]) % n + n) % n);
      kernels::AddGroupSums(prefix + static_cast<std::size_t>(r) * cells * sensors, sensors,
                            changes.cells.data(), changes.cell_starts[list],
                            changes.groups.data() + changes.group_starts[list],
                            changes.group_starts[list + 1] - changes.group_starts[list], ring);
    }
    for (std::size_t k = 0; k < sensors; ++k) {
      const std::size_t j = (j0 + sensors - k) % sensors;
      for (std::size_t d = 0; d < bins; ++d) hist[k * bins + d] += ring[d * sensors + j];
    }
  }
  // The run through β = n − 1 (table slice o_k − 1) wraps: the column mass.
  for (std::size_t i = 0; i < cells; ++i) {
    if (column[i] == 0) continue;
    const std::size_t at = geometry.Index(0, b, 0) + i;
    for (std::size_t k = 0; k < sensors; ++k) {
      const int slice = ((offsets[k] + n - 1) % n + n) % n;
      hist[k * bins + table.BinAt(at + slice * geometry.slice_stride())] += column[i];
    }
  }
}

}  // namespace amloc
