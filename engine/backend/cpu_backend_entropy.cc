// The CPU backend's expected-entropy sums (docs/model.md §1): the range
// histograms of the belief, swept along θ over the bin changes, and the
// exhaustive expected entropy, in parallel over slices or row blocks.
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/backend/cpu_backend.h"
#include "engine/backend/cpu_parallel.h"
#include "kernels/belief_kernels.h"
#include "kernels/histogram_kernels.h"

namespace amloc {
namespace {

// Rows per block of the range-histogram sweep: its prefix sums (4 rows of doubles)
// and histograms stay in L1 and L2, and a 100-row grid gives 25 tasks.
constexpr int kHistogramBlockRows = 4;

}  // namespace

using cpu::ForEachSlice;
using cpu::Wrap;

std::vector<double> CpuBackend::RangeHistogram(const RangeTable& table, int offset, int num_bins) {
  const int n = geometry_.ntheta();
  const std::size_t stride = geometry_.row_stride();
  std::vector<std::vector<double>> per_slice(n);
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    if (span.empty()) return;
    per_slice[it].assign(num_bins, 0.0);
    const std::size_t at = geometry_.Index((it + offset) % n, span.first, 0);
    const float* bel = belief_.Row(it, span.first);
    const std::size_t count = span.rows() * stride;
    if (table.wide()) {
      kernels::AccumulateHistogram(table.bins16.data() + at, bel, count, per_slice[it].data());
    } else {
      kernels::AccumulateHistogram(table.bins8.data() + at, bel, count, per_slice[it].data());
    }
  });
  std::vector<double> histogram(num_bins, 0.0);
  for (const std::vector<double>& h : per_slice) {
    for (std::size_t d = 0; d < h.size(); ++d) histogram[d] += h[d];
  }
  return histogram;
}

const BinChanges& CpuBackend::BinChangesOf(const RangeTable& table, int num_bins, int block_rows) {
  for (const auto& [of, changes] : bin_changes_) {
    if (of == &table && changes->block_rows == block_rows) return *changes;
  }
  auto changes = std::make_unique<BinChanges>();
  arena_.execute([&] { *changes = FindBinChanges(table, geometry_, block_rows, num_bins); });
  bin_changes_.emplace_back(&table, std::move(changes));
  return *bin_changes_.back().second;
}

std::vector<std::vector<double>> CpuBackend::RangeHistograms(const RangeTable& table,
                                                             const std::vector<int>& offsets,
                                                             int num_bins) {
  ApplyPendingScale();
  const int n = geometry_.ntheta();
  std::size_t busy_rows = 0;
  for (const Span& span : spans_) busy_rows += span.empty() ? 0 : span.rows();
  // A concentrated belief: scattering its few rows beats a sweep over every cell.
  if (busy_rows * 4 < static_cast<std::size_t>(n) * geometry_.ny()) {
    std::vector<std::vector<double>> histograms;
    for (int offset : offsets) histograms.push_back(RangeHistogram(table, offset, num_bins));
    return histograms;
  }
  std::vector<int> wrapped(offsets.size());
  for (std::size_t k = 0; k < offsets.size(); ++k) wrapped[k] = Wrap(offsets[k], n);
  // A ring's sensors sum every group at once, in blocks of one row.
  const int step = RingStep(wrapped, n);
  const BinChanges& changes = BinChangesOf(table, num_bins, step > 0 ? 1 : kHistogramBlockRows);
  std::vector<SliceRows> rows(n);
  for (int it = 0; it < n; ++it) rows[it] = {spans_[it].first, spans_[it].last};
  const std::size_t sensors = offsets.size(), bins = static_cast<std::size_t>(num_bins);
  // Per block: every sensor's histogram of that block's rows, summed in block order.
  std::vector<double> partial(static_cast<std::size_t>(changes.blocks) * sensors * bins, 0.0);
  const std::size_t prefix_size = changes.block_stride * (step > 0 ? n + 1 : 1);
  tbb::enumerable_thread_specific<std::vector<double>> prefix(
      [&] { return std::vector<double>(prefix_size); });
  tbb::enumerable_thread_specific<std::vector<double>> ring(
      [&] { return std::vector<double>(step > 0 ? sensors * bins : 0); });
  arena_.execute([&] {
    tbb::parallel_for(0, changes.blocks, [&](int b) {
      double* hist = partial.data() + b * sensors * bins;
      if (step > 0) {
        AddRowHistogramsOfRing(changes, b, table, geometry_, belief_.data(), rows, wrapped, step,
                               num_bins, prefix.local().data(), ring.local().data(), hist);
      } else {
        AddBlockHistograms(changes, b, table, geometry_, belief_.data(), rows, wrapped, num_bins,
                           prefix.local().data(), hist);
      }
    });
  });
  std::vector<std::vector<double>> histograms(sensors, std::vector<double>(bins, 0.0));
  for (int b = 0; b < changes.blocks; ++b) {
    for (std::size_t k = 0; k < sensors; ++k) {
      const double* in = partial.data() + (b * sensors + k) * bins;
      for (std::size_t d = 0; d < bins; ++d) histograms[k][d] += in[d];
    }
  }
  return histograms;
}

double CpuBackend::ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                             const std::vector<double>& likelihood, int num_bins) {
  ApplyPendingScale();
  const int n = geometry_.ntheta(), nx = geometry_.nx();
  const std::size_t bins = static_cast<std::size_t>(num_bins);
  // P(s | d) and ln P(s | d) by column, so the inner loop over s runs contiguously.
  std::vector<double> column(bins * bins), log_column(bins * bins);
  for (std::size_t s = 0; s < bins; ++s) {
    for (std::size_t d = 0; d < bins; ++d) {
      const double p = likelihood[s * bins + d];
      column[d * bins + s] = p;
      log_column[d * bins + s] = p > 0 ? std::log(p) : 0.0;
    }
  }
  // Per slice and reading s: Σ_l q and Σ_l q ln q with q = P(s | d(l)) Bel(l),
  // where ln q = ln P(s | d) + ln Bel(l) so each cell takes one logarithm.
  std::vector<std::vector<double>> mass(n), q_log_q(n);
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    if (span.empty()) return;
    mass[it].assign(bins, 0.0);
    q_log_q[it].assign(bins, 0.0);
    double* m = mass[it].data();
    double* h = q_log_q[it].data();
    for (int iy = span.first; iy <= span.last; ++iy) {
      const float* bel = belief_.Row(it, iy);
      const std::size_t at = geometry_.Index((it + offset) % n, iy, 0);
      for (int ix = 0; ix < nx; ++ix) {
        const double b = bel[ix];
        if (b == 0) continue;
        const double log_b = std::log(b);
        const std::size_t d = table.wide() ? table.bins16[at + ix] : table.bins8[at + ix];
        const double* p = column.data() + d * bins;
        const double* log_p = log_column.data() + d * bins;
        for (std::size_t s = 0; s < bins; ++s) {
          const double q = p[s] * b;
          m[s] += q;
          h[s] += q * (log_p[s] + log_b);
        }
      }
    }
  });
  // Σ_s p(s) H(Bel_s) with p(s) H(Bel_s) = (m_s ln m_s − Σ_l q ln q) / T, where
  // m_s = Σ_l q and T = Σ_s m_s = Σ Bel normalises the belief in double.
  double expected = 0, total = 0;
  for (std::size_t s = 0; s < bins; ++s) {
    double m_s = 0, q_s = 0;
    for (int it = 0; it < n; ++it) {
      if (mass[it].empty()) continue;
      m_s += mass[it][s];
      q_s += q_log_q[it][s];
    }
    total += m_s;
    if (m_s > 0) expected += m_s * std::log(m_s) - q_s;
  }
  return total > 0 ? expected / total : 0.0;
}

}  // namespace amloc
