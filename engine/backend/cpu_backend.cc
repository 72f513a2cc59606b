#include "engine/backend/cpu_backend.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "kernels/belief_kernels.h"
#include "kernels/histogram_kernels.h"

namespace amloc {
namespace {

// Cells per lookup chunk: 16 KiB of sums, well inside a 32 KiB L1 data cache.
constexpr std::size_t kLookupChunk = 4096;

// Rows per block of the range-histogram sweep: its prefix sums (4 rows of doubles)
// and histograms stay in L1 and L2, and a 100-row grid gives 25 tasks.
constexpr int kHistogramBlockRows = 4;

int Wrap(int i, int n) { return ((i % n) + n) % n; }

bool RowIsZero(const float* row, int nx) {
  return std::all_of(row, row + nx, [](float v) { return v == 0.0f; });
}

// Runs `body(it)` for every slice in parallel, one slice per task.
template <typename Body>
void ForEachSlice(tbb::task_arena& arena, int slices, const Body& body) {
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, slices, 1), [&](const tbb::blocked_range<int>& r) {
      for (int it = r.begin(); it != r.end(); ++it) body(it);
    });
  });
}

}  // namespace

CpuBackend::CpuBackend(std::shared_ptr<const RangeTableSet> tables,
                       const AlignedBuffer<std::uint8_t>& free_mask, int threads)
    : tables_(std::move(tables)),
      free_mask_(free_mask),
      geometry_(tables_->geometry),
      arena_(threads > 0 ? threads : tbb::task_arena::automatic),
      belief_(geometry_),
      scratch_(geometry_),
      spans_(geometry_.ntheta()),
      scratch_spans_(geometry_.ntheta()),
      slice_sums_(geometry_.ntheta(), 0.0),
      y_pass_([this] { return AlignedBuffer<float>(geometry_.slice_stride()); }) {}

std::string CpuBackend::Describe() const {
  return std::string("cpu ") + kernels::ActiveTargetName() + " x" +
         std::to_string(arena_.max_concurrency()) + " threads";
}

void CpuBackend::SetBelief(const Belief& belief) {
  std::memcpy(belief_.data(), belief.data(), geometry_.padded_size() * sizeof(float));
  for (int it = 0; it < geometry_.ntheta(); ++it) {
    Span span{0, geometry_.ny() - 1};
    while (!span.empty() && RowIsZero(belief_.Row(it, span.first), geometry_.nx())) ++span.first;
    while (!span.empty() && RowIsZero(belief_.Row(it, span.last), geometry_.nx())) --span.last;
    spans_[it] = span;
  }
}

double CpuBackend::SumSlices() const {
  double total = 0;
  for (double s : slice_sums_) total += s;
  return total;
}

void CpuBackend::Renormalize(double total) {
  const int nx = geometry_.nx();
  const std::size_t stride = geometry_.row_stride();
  const float factor = static_cast<float>(1.0 / total);
  ForEachSlice(arena_, geometry_.ntheta(), [&](int it) {
    Span& span = spans_[it];
    if (span.empty()) return;
    if (slice_sums_[it] == 0) {
      std::memset(belief_.Row(it, span.first), 0, span.rows() * stride * sizeof(float));
      span = Span{};
      return;
    }
    kernels::Scale(belief_.Row(it, span.first), span.rows() * stride, factor);
    while (!span.empty() && RowIsZero(belief_.Row(it, span.first), nx)) ++span.first;
    while (!span.empty() && RowIsZero(belief_.Row(it, span.last), nx)) --span.last;
  });
}

UpdateResult CpuBackend::ApplyMotion(const MotionPlan& plan) {
  if (plan.identity) return UpdateResult{1.0};
  const int n = geometry_.ntheta(), ny = geometry_.ny(), nx = geometry_.nx();
  const std::size_t stride = geometry_.row_stride();
  // A whole run of rows can be shifted along x in one call when the row padding
  // (zeros) absorbs the shift; otherwise each row is shifted on its own.
  const std::ptrdiff_t padding = static_cast<std::ptrdiff_t>(stride) - nx;

  // Phase 1, per source slice: the separable shift-and-blur, y first, then x.
  ForEachSlice(arena_, n, [&](int it) {
    const Span in = spans_[it];
    const ShiftKernel& ky = plan.y_kernels[it];
    const ShiftKernel& kx = plan.x_kernels[it];
    const int taps_y = static_cast<int>(ky.weights.size());
    Span out{std::max(0, in.first + ky.first), std::min(ny - 1, in.last + ky.first + taps_y - 1)};
    if (in.empty() || out.empty()) {
      scratch_spans_[it] = Span{};
      return;
    }
    float* between = y_pass_.local().data();
    std::memset(between + out.first * stride, 0, out.rows() * stride * sizeof(float));
    for (int j = 0; j < taps_y; ++j) {
      const int s = ky.first + j;
      const int first = std::max(out.first, in.first + s), last = std::min(out.last, in.last + s);
      if (first > last) continue;
      kernels::AddShiftedScaled(belief_.Row(it, first - s), between + first * stride,
                                (last - first + 1) * stride, 0, ky.weights[j]);
    }
    float* shifted = scratch_.Row(it, out.first);
    const float* source = between + out.first * stride;
    std::memset(shifted, 0, out.rows() * stride * sizeof(float));
    for (std::size_t j = 0; j < kx.weights.size(); ++j) {
      const std::ptrdiff_t s = kx.first + static_cast<std::ptrdiff_t>(j);
      if (std::abs(s) <= padding) {
        kernels::AddShiftedScaled(source, shifted, out.rows() * stride, s, kx.weights[j]);
      } else {
        for (int r = 0; r < out.rows(); ++r) {
          kernels::AddShiftedScaled(source + r * stride, shifted + r * stride, nx, s,
                                    kx.weights[j]);
        }
      }
    }
    scratch_spans_[it] = out;
  });
  // Phase 2, per output slice: mix the shifted slices over θ, drop the mass on
  // non-free cells (and in the row padding), and sum the slice. Output slices are
  // handed out in contiguous runs, so neighbouring outputs reuse their sources
  // from cache.
  ForEachSlice(arena_, n, [&](int it) {
    std::vector<const float*> rows;
    std::vector<float> weights;
    Span mixed{ny, -1};
    for (std::size_t j = 0; j < plan.theta.weights.size(); ++j) {
      const Span& src = scratch_spans_[Wrap(it - plan.theta.first - static_cast<int>(j), n)];
      if (src.empty()) continue;
      mixed.first = std::min(mixed.first, src.first);
      mixed.last = std::max(mixed.last, src.last);
    }
    // Rows that held mass before and are not rewritten now must become zero.
    Span& span = spans_[it];
    for (int iy = span.first; iy <= span.last; ++iy) {
      if (iy < mixed.first || iy > mixed.last)
        std::memset(belief_.Row(it, iy), 0, stride * sizeof(float));
    }
    slice_sums_[it] = 0;
    if (mixed.empty()) {
      span = Span{};
      return;
    }
    span = mixed;
    // Split the rows where the set of contributing slices changes, and mix each
    // piece in one pass.
    std::vector<int> cuts{mixed.first, mixed.last + 1};
    for (std::size_t j = 0; j < plan.theta.weights.size(); ++j) {
      const Span& src = scratch_spans_[Wrap(it - plan.theta.first - static_cast<int>(j), n)];
      if (src.empty()) continue;
      cuts.push_back(src.first);
      cuts.push_back(src.last + 1);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const int first = cuts[c], last = cuts[c + 1] - 1;
      rows.clear();
      weights.clear();
      for (std::size_t j = 0; j < plan.theta.weights.size(); ++j) {
        const int source = Wrap(it - plan.theta.first - static_cast<int>(j), n);
        const Span& src = scratch_spans_[source];
        if (src.empty() || src.first > first || src.last < last) continue;
        rows.push_back(scratch_.Row(source, first));
        weights.push_back(plan.theta.weights[j]);
      }
      kernels::WeightedSum(rows.data(), weights.data(), rows.size(), (last - first + 1) * stride,
                           belief_.Row(it, first));
    }
    float* out = belief_.Row(it, span.first);
    kernels::ApplyMask(out, free_mask_.data() + span.first * stride, span.rows() * stride);
    slice_sums_[it] = kernels::Sum(out, span.rows() * stride);
  });
  const double total = SumSlices();
  Renormalize(total > 0 ? total : 1.0);
  return UpdateResult{total};
}

UpdateResult CpuBackend::ApplyBeams(const std::vector<BeamLikelihood>& beams) {
  if (beams.empty()) return UpdateResult{1.0};
  const int n = geometry_.ntheta();
  const std::size_t stride = geometry_.row_stride();
  std::vector<float> slice_max(n, -std::numeric_limits<float>::infinity());
  // Phase A: the scan's log-likelihood per cell, and its maximum where Bel > 0.
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    if (span.empty()) return;
    const std::size_t count = span.rows() * stride;
    float* acc = scratch_.Row(it, span.first);
    std::memset(acc, 0, count * sizeof(float));
    // Beam by beam over chunks that stay in the L1 cache while every beam adds in.
    for (std::size_t chunk = 0; chunk < count; chunk += kLookupChunk) {
      const std::size_t length = std::min(kLookupChunk, count - chunk);
      for (const BeamLikelihood& beam : beams) {
        const RangeTable& table = tables_->tables[beam.table];
        const std::size_t at = geometry_.Index((it + beam.offset) % n, span.first, 0) + chunk;
        if (table.wide()) {
          kernels::AddLookup(table.bins16.data() + at, beam.log_likelihood, length, acc + chunk);
        } else {
          kernels::AddLookup(table.bins8.data() + at, beam.log_likelihood, length, acc + chunk);
        }
      }
    }
    slice_max[it] = kernels::MaxWherePositive(acc, belief_.Row(it, span.first), count);
  });
  const float offset = *std::max_element(slice_max.begin(), slice_max.end());
  if (!std::isfinite(offset)) return UpdateResult{0.0};
  // Phase B: Bel ← Bel · exp(log-likelihood − max), and each slice's sum.
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    slice_sums_[it] = 0;
    if (span.empty()) return;
    const std::size_t count = span.rows() * stride;
    float* bel = belief_.Row(it, span.first);
    kernels::MultiplyByExp(bel, scratch_.Row(it, span.first), count, offset);
    slice_sums_[it] = kernels::Sum(bel, count);
  });
  const double total = SumSlices();
  Renormalize(total > 0 ? total : 1.0);
  return UpdateResult{total};
}

double CpuBackend::Normalize() {
  const double total = TotalMass();
  Renormalize(total > 0 ? total : 1.0);
  return total;
}

std::size_t CpuBackend::ArgMax() {
  const int n = geometry_.ntheta();
  const std::size_t stride = geometry_.row_stride();
  std::vector<std::pair<float, std::size_t>> best(n, {-1.0f, 0});
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    if (span.empty()) return;
    const float* first = belief_.Row(it, span.first);
    const float* last = first + span.rows() * stride;
    const float* peak = std::max_element(first, last);  // first of equal maxima
    best[it] = {*peak, geometry_.Index(it, span.first, 0) + static_cast<std::size_t>(peak - first)};
  });
  std::pair<float, std::size_t> top{-1.0f, 0};
  for (const auto& b : best) {
    if (b.first > top.first) top = b;
  }
  return top.second;
}

double CpuBackend::TotalMass() {
  ForEachSlice(arena_, geometry_.ntheta(), [&](int it) {
    const Span& span = spans_[it];
    slice_sums_[it] = span.empty() ? 0.0
                                   : kernels::Sum(belief_.Row(it, span.first),
                                                  span.rows() * geometry_.row_stride());
  });
  return SumSlices();
}

double CpuBackend::Entropy() {
  const int n = geometry_.ntheta();
  std::vector<double> terms(n, 0.0);
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    if (!span.empty()) {
      terms[it] =
          kernels::EntropySum(belief_.Row(it, span.first), span.rows() * geometry_.row_stride());
    }
  });
  double entropy = 0;
  for (double t : terms) entropy += t;
  return entropy;
}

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

const BinChanges& CpuBackend::BinChangesOf(const RangeTable& table, int num_bins) {
  for (const auto& [of, changes] : bin_changes_) {
    if (of == &table) return *changes;
  }
  auto changes = std::make_unique<BinChanges>();
  arena_.execute(
      [&] { *changes = FindBinChanges(table, geometry_, kHistogramBlockRows, num_bins); });
  bin_changes_.emplace_back(&table, std::move(changes));
  return *bin_changes_.back().second;
}

std::vector<std::vector<double>> CpuBackend::RangeHistograms(const RangeTable& table,
                                                             const std::vector<int>& offsets,
                                                             int num_bins) {
  const int n = geometry_.ntheta();
  std::size_t busy_rows = 0;
  for (const Span& span : spans_) busy_rows += span.empty() ? 0 : span.rows();
  // A concentrated belief: scattering its few rows beats a sweep over every cell.
  if (busy_rows * 4 < static_cast<std::size_t>(n) * geometry_.ny()) {
    std::vector<std::vector<double>> histograms;
    for (int offset : offsets) histograms.push_back(RangeHistogram(table, offset, num_bins));
    return histograms;
  }
  const BinChanges& changes = BinChangesOf(table, num_bins);
  std::vector<int> wrapped(offsets.size());
  for (std::size_t k = 0; k < offsets.size(); ++k) wrapped[k] = Wrap(offsets[k], n);
  std::vector<SliceRows> rows(n);
  for (int it = 0; it < n; ++it) rows[it] = {spans_[it].first, spans_[it].last};
  const std::size_t sensors = offsets.size(), bins = static_cast<std::size_t>(num_bins);
  // Per block: every sensor's histogram of that block's rows, summed in block order.
  std::vector<double> partial(static_cast<std::size_t>(changes.blocks) * sensors * bins, 0.0);
  tbb::enumerable_thread_specific<std::vector<double>> prefix(
      [&] { return std::vector<double>(changes.block_stride); });
  arena_.execute([&] {
    tbb::parallel_for(0, changes.blocks, [&](int b) {
      AddBlockHistograms(changes, b, table, geometry_, belief_.data(), rows, wrapped, num_bins,
                         prefix.local().data(), partial.data() + b * sensors * bins);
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

double CpuBackend::MixUniform(double epsilon) {
  if (epsilon <= 0) return 1;
  const int ny = geometry_.ny(), nx = geometry_.nx();
  const std::size_t stride = geometry_.row_stride();
  // The rows with free cells, and how many free (x, y) cells there are.
  Span free_rows{ny, -1};
  std::size_t free_xy = 0;
  for (int iy = 0; iy < ny; ++iy) {
    const std::uint8_t* mask = free_mask_.data() + iy * stride;
    const auto in_row = static_cast<std::size_t>(
        std::count_if(mask, mask + nx, [](std::uint8_t m) { return m != 0; }));
    if (in_row == 0) continue;
    free_xy += in_row;
    free_rows.first = std::min(free_rows.first, iy);
    free_rows.last = std::max(free_rows.last, iy);
  }
  if (free_xy == 0) return 1;
  const float keep = static_cast<float>(1 - epsilon);
  const float share =
      static_cast<float>(epsilon / (static_cast<double>(free_xy) * geometry_.ntheta()));
  ForEachSlice(arena_, geometry_.ntheta(), [&](int it) {
    Span& span = spans_[it];
    // Every free row now holds mass: the span grows to cover them all.
    const Span rows = span.empty() ? free_rows
                                   : Span{std::min(span.first, free_rows.first),
                                          std::max(span.last, free_rows.last)};
    for (int iy = rows.first; iy <= rows.last; ++iy) {
      float* row = belief_.Row(it, iy);
      const std::uint8_t* mask = free_mask_.data() + iy * stride;
      for (int ix = 0; ix < nx; ++ix) row[ix] = keep * row[ix] + (mask[ix] != 0 ? share : 0.0f);
    }
    span = rows;
    slice_sums_[it] = kernels::Sum(belief_.Row(it, span.first), span.rows() * stride);
  });
  const double total = SumSlices();
  Renormalize(total);
  return total;
}

}  // namespace amloc
