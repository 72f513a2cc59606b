#include "engine/backend/cpu_backend.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>

#include "engine/backend/cpu_parallel.h"
#include "kernels/belief_kernels.h"

namespace amloc {
namespace {

using cpu::ForEachSlice;
using cpu::ForEachSliceInOrder;
using cpu::RowIsZero;
using cpu::Wrap;

// Output slices per sliding-window θ mix of the motion update: 8 outputs read
// 8 + taps − 1 sources (19 for the bench's 12 taps) instead of 8 · taps, each
// once per vector (SlidingWeightedSum's fast path for eight outputs). A source is
// then read about (taps + 7) / 8 times instead of (taps + 3) / 4 (2.4 instead of
// 3.75 times for 12 taps), from L3 where a thread's ring outgrows its L2.
constexpr int kMixGroup = 8;

// Chunks of θ per thread in the motion update: more than one, so a thread slowed
// by other work hands chunks to the others.
constexpr int kChunksPerThread = 2;

// Returns the slices 0 … n − 1 in steps of `step` (mod n): r, r + step, r + 2·step,
// … for each residue r below gcd(step, n). Beams whose table offsets differ by
// `step` then read, at slice it + step, the table slices read at it, one beam along.
std::vector<int> SliceOrder(int n, int step) {
  step = Wrap(step, n);
  if (step == 0) step = 1;
  const int cycles = std::gcd(step, n);
  std::vector<int> order;
  order.reserve(n);
  for (int r = 0; r < cycles; ++r) {
    for (int j = 0; j < n / cycles; ++j) order.push_back((r + j * step) % n);
  }
  return order;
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
  pending_total_ = 0;
  if (&belief != &belief_)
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
  const std::size_t stride = geometry_.row_stride();
  const float factor = static_cast<float>(1.0 / total);
  ForEachSlice(arena_, geometry_.ntheta(), [&](int it) {
    const Span& span = spans_[it];
    if (!span.empty() && slice_sums_[it] != 0) {
      kernels::Scale(belief_.Row(it, span.first), span.rows() * stride, factor);
    }
    TrimSpan(it);
  });
  pending_total_ = 0;
}

void CpuBackend::TrimSpan(int it) {
  const int nx = geometry_.nx();
  Span& span = spans_[it];
  if (span.empty()) return;
  if (slice_sums_[it] == 0) {
    std::memset(belief_.Row(it, span.first), 0,
                span.rows() * geometry_.row_stride() * sizeof(float));
    span = Span{};
    return;
  }
  while (!span.empty() && RowIsZero(belief_.Row(it, span.first), nx)) ++span.first;
  while (!span.empty() && RowIsZero(belief_.Row(it, span.last), nx)) --span.last;
}

void CpuBackend::ApplyPendingScale() {
  if (pending_total_ > 0) Renormalize(pending_total_);
}

UpdateResult CpuBackend::ApplyMotion(const MotionPlan& plan) {
  if (plan.identity) return UpdateResult{1.0};
  ApplyPendingScale();
  const int n = geometry_.ntheta(), ny = geometry_.ny(), nx = geometry_.nx();
  const std::size_t stride = geometry_.row_stride();
  // A whole run of rows can be shifted along x in one call when the row padding
  // (zeros) absorbs the shift; otherwise each row is shifted on its own.
  const std::ptrdiff_t padding = static_cast<std::ptrdiff_t>(stride) - nx;

  // Phase 1, per source slice: the separable shift-and-blur, y first, then x.
  // Where each source slice's shifted rows are (row 0 of the slice).
  std::vector<float*> shifted_at(n, nullptr);
  const auto shifted_row = [&](int it, int iy) { return shifted_at[it] + iy * stride; };
  const auto shift_slice = [&](int it, float* slot) {
    shifted_at[it] = slot;
    const Span in = spans_[it];
    const ShiftKernel& ky = plan.y_kernels[it];
    const ShiftKernel& kx = plan.x_kernels[it];
    const int taps_y = static_cast<int>(ky.weights.size());
    Span out{std::max(0, in.first + ky.first), std::min(ny - 1, in.last + ky.first + taps_y - 1)};
    if (in.empty() || out.empty()) {
      scratch_spans_[it] = Span{};
      return;
    }
    // Each pass writes every element of its rows once (ShiftedWeightedSum), instead
    // of zeroing them and adding one tap at a time.
    std::vector<std::ptrdiff_t> shifts(std::max(ky.weights.size(), kx.weights.size()));
    float* between = y_pass_.local().data() + out.first * stride;
    const auto row = static_cast<std::ptrdiff_t>(stride);
    for (int j = 0; j < taps_y; ++j) shifts[j] = (ky.first + j + in.first - out.first) * row;
    kernels::ShiftedWeightedSum(belief_.Row(it, in.first), in.rows() * stride, shifts.data(),
                                ky.weights.data(), ky.weights.size(), out.rows() * stride, between);
    float* shifted = slot + out.first * stride;
    std::ptrdiff_t largest = 0;
    for (std::size_t j = 0; j < kx.weights.size(); ++j) {
      shifts[j] = kx.first + static_cast<std::ptrdiff_t>(j);
      largest = std::max(largest, std::abs(shifts[j]));
    }
    if (largest <= padding) {
      // The padding (zeros) absorbs every shift: the run of rows is one row.
      kernels::ShiftedWeightedSum(between, out.rows() * stride, shifts.data(), kx.weights.data(),
                                  kx.weights.size(), out.rows() * stride, shifted);
    } else {
      // Row by row; the padding of `shifted` is masked off in phase 2.
      for (int r = 0; r < out.rows(); ++r) {
        kernels::ShiftedWeightedSum(between + r * stride, nx, shifts.data(), kx.weights.data(),
                                    kx.weights.size(), stride, shifted + r * stride);
      }
    }
    scratch_spans_[it] = out;
  };
  // Phase 2, per output slice: mix the shifted slices over θ, drop the mass on
  // non-free cells (and in the row padding), and sum the slice.
  const int taps = static_cast<int>(plan.theta.weights.size());
  const auto source_of = [&](int it, int j) { return Wrap(it - plan.theta.first - j, n); };
  // Drops the mass on non-free cells and sums output slice `it`.
  const auto finish = [&](int it) {
    const Span& span = spans_[it];
    float* out = belief_.Row(it, span.first);
    slice_sums_[it] =
        kernels::MaskAndSum(out, free_mask_.data() + span.first * stride, span.rows() * stride);
    TrimSpan(it);
  };
  // Zeroes the rows of output slice `it` that held mass and are outside `mixed`.
  const auto clear_outside = [&](int it, const Span& mixed) {
    const Span& span = spans_[it];
    for (int iy = span.first; iy <= span.last; ++iy) {
      if (iy < mixed.first || iy > mixed.last)
        std::memset(belief_.Row(it, iy), 0, stride * sizeof(float));
    }
  };
  // Mixes output slice `it` except rows `skip` (left to the caller, who mixes them
  // with every tap); returns false when no source holds mass.
  const auto mix_rows = [&](int it, const Span& skip) {
    std::vector<const float*> rows;
    std::vector<float> weights;
    Span mixed{ny, -1};
    for (int j = 0; j < taps; ++j) {
      const Span& src = scratch_spans_[source_of(it, j)];
      if (src.empty()) continue;
      mixed.first = std::min(mixed.first, src.first);
      mixed.last = std::max(mixed.last, src.last);
    }
    // Rows that held mass before and are not rewritten now must become zero.
    clear_outside(it, mixed);
    Span& span = spans_[it];
    slice_sums_[it] = 0;
    if (mixed.empty()) {
      span = Span{};
      return false;
    }
    span = mixed;
    // Split the rows where the set of contributing slices changes, and mix each
    // piece in one pass.
    std::vector<int> cuts{mixed.first, mixed.last + 1};
    if (!skip.empty()) {
      cuts.push_back(skip.first);
      cuts.push_back(skip.last + 1);
    }
    for (int j = 0; j < taps; ++j) {
      const Span& src = scratch_spans_[source_of(it, j)];
      if (src.empty()) continue;
      cuts.push_back(src.first);
      cuts.push_back(src.last + 1);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const int first = cuts[c], last = cuts[c + 1] - 1;
      if (first >= mixed.first && last <= mixed.last && first >= skip.first && last <= skip.last) {
        continue;  // inside `skip`
      }
      rows.clear();
      weights.clear();
      for (int j = 0; j < taps; ++j) {
        const int source = source_of(it, j);
        const Span& src = scratch_spans_[source];
        if (src.empty() || src.first > first || src.last < last) continue;
        rows.push_back(shifted_row(source, first));
        weights.push_back(plan.theta.weights[j]);
      }
      kernels::WeightedSum(rows.data(), weights.data(), rows.size(), (last - first + 1) * stride,
                           belief_.Row(it, first));
    }
    return true;
  };
  // Groups of kMixGroup outputs: the rows every source of the group holds are
  // mixed in one sliding-window pass, which reads each source row once per group
  // instead of once per output (the same bits as WeightedSum); the rows outside
  // (a few at the edges of the spans) go output by output.
  const auto mix_group = [&](int group) {
    const int first_out = group * kMixGroup;
    const int outputs = std::min(kMixGroup, n - first_out);
    // window[m], m = g + taps − 1 − j: the source of output first_out + g at tap j.
    const int window_size = outputs + taps - 1;
    Span common{0, ny - 1};
    for (int m = 0; m < window_size; ++m) {
      const Span& src = scratch_spans_[source_of(first_out + m, taps - 1)];
      common.first = std::max(common.first, src.first);
      common.last = std::min(common.last, src.last);
    }
    if (taps == 0) common = Span{};
    bool any[kMixGroup] = {};
    for (int g = 0; g < outputs; ++g) any[g] = mix_rows(first_out + g, common);
    if (!common.empty()) {
      std::vector<const float*> window(window_size);
      for (int m = 0; m < window_size; ++m) {
        window[m] = shifted_row(source_of(first_out + m, taps - 1), common.first);
      }
      std::vector<float*> dsts(outputs);
      for (int g = 0; g < outputs; ++g) dsts[g] = belief_.Row(first_out + g, common.first);
      kernels::SlidingWeightedSum(window.data(), plan.theta.weights.data(), taps, outputs,
                                  common.rows() * stride, dsts.data());
    }
    for (int g = 0; g < outputs; ++g) {
      if (any[g]) finish(first_out + g);
    }
  };
  // The outputs in contiguous chunks of whole mix groups, one task each. A chunk
  // shifts its own slices just before its groups read them, so they are read back
  // from cache; the slices it reads outside its own outputs (the θ halo) are
  // shifted first, before any chunk overwrites a belief slice.
  const int groups = (n + kMixGroup - 1) / kMixGroup;
  const int chunks = std::min(groups, kChunksPerThread * arena_.max_concurrency());
  const auto first_group = [&](int c) { return c * groups / chunks; };
  const auto first_output = [&](int c) { return std::min(n, first_group(c) * kMixGroup); };
  std::vector<char> shifted(n, 0);
  std::vector<int> halo;
  for (int c = 0; c < chunks; ++c) {
    const int begin = first_output(c), end = first_output(c + 1);
    for (int s = begin - plan.theta.first - taps + 1; s < end - plan.theta.first; ++s) {
      const int source = Wrap(s, n);
      if ((s >= begin && s < end) || shifted[source]) continue;
      shifted[source] = 1;
      halo.push_back(source);
    }
  }
  // The halo slices go to the first slices of scratch_, and a chunk's own slices to
  // a ring of `ring_slots` slices of scratch_ that belongs to its thread, each slot
  // reused once no later group of the chunk reads it, so they stay in cache instead
  // of going to memory. Where the rings would not be shorter than the chunks or
  // not fit, every slice goes to its own slice of scratch_.
  int longest_chunk = 0;
  for (int c = 0; c < chunks; ++c) {
    longest_chunk = std::max(longest_chunk, first_output(c + 1) - first_output(c));
  }
  // A slot is rewritten ring_slots slices on, after every output that reads its
  // slice (up to slice + first + taps − 1) is mixed.
  const int ring_slots = kMixGroup + taps - 1 + std::max(plan.theta.first, 0);
  const int halo_slices = static_cast<int>(halo.size());
  const bool use_ring =
      ring_slots < longest_chunk && halo_slices + arena_.max_concurrency() * ring_slots <= n;
  ForEachSlice(arena_, halo_slices,
               [&](int k) { shift_slice(halo[k], scratch_.Row(use_ring ? k : halo[k], 0)); });
  ForEachSlice(arena_, chunks, [&](int c) {
    const int begin = first_output(c), end = first_output(c + 1);
    const int ring = halo_slices + tbb::this_task_arena::current_thread_index() * ring_slots;
    const auto slot = [&](int it) {
      return scratch_.Row(use_ring ? ring + (it - begin) % ring_slots : it, 0);
    };
    int next = begin;  // own slices below `next` are shifted
    for (int group = first_group(c); group < first_group(c + 1); ++group) {
      // The group overwrites slices up to `last` and reads sources up to last − first.
      const int last = std::min(n, (group + 1) * kMixGroup) - 1;
      const int needed = std::min(end - 1, std::max(last, last - plan.theta.first));
      for (; next <= needed; ++next) {
        if (!shifted[next]) shift_slice(next, slot(next));
      }
      mix_group(group);
    }
  });
  // The renormalisation is left to the sensor update, which multiplies each cell by
  // the same factor in its exponential pass: the same bits, one pass over the
  // belief fewer; every other reader applies it first. Rounded to
  // nearest, a factor above 1/2 (Σ Bel < 2; Σ Bel is 1 ± 1e-7 where nothing is
  // lost) turns no positive cell into 0, so the spans `finish` trimmed stay right.
  const double total = SumSlices();
  if (total > 0 && total < 2) {
    pending_total_ = total;
  } else {
    Renormalize(total > 0 ? total : 1.0);
  }
  return UpdateResult{total};
}

UpdateResult CpuBackend::ApplyBeams(const std::vector<BeamLikelihood>& beams) {
  if (beams.empty()) return UpdateResult{1.0};
  const int n = geometry_.ntheta();
  const std::size_t stride = geometry_.row_stride();
  const std::size_t entries = static_cast<std::size_t>(tables_->binning.num_bins());
  const bool wide = tables_->tables[beams.front().table].wide();
  const float kNegInf = -std::numeric_limits<float>::infinity();
  std::vector<float> slice_max(n, kNegInf);
  // Phase A: the scan's log-likelihood per cell, and its maximum where Bel > 0.
  // A ring's beams share one table at offsets `step` apart: visiting slices in
  // steps of `step` rereads all but one of the previous slice's table slices from
  // cache.
  const int step = beams.size() > 1 ? beams[1].offset - beams[0].offset : 1;
  ForEachSliceInOrder(arena_, SliceOrder(n, step), [&](int it) {
    const Span& span = spans_[it];
    if (span.empty()) return;
    const std::size_t count = span.rows() * stride;
    std::vector<const float*> rows(beams.size());
    std::vector<const std::uint8_t*> bins8(beams.size());
    std::vector<const std::uint16_t*> bins16(beams.size());
    for (std::size_t k = 0; k < beams.size(); ++k) {
      const RangeTable& table = tables_->tables[beams[k].table];
      const std::size_t at = geometry_.Index((it + beams[k].offset) % n, span.first, 0);
      rows[k] = beams[k].log_likelihood;
      if (wide) {
        bins16[k] = table.bins16.data() + at;
      } else {
        bins8[k] = table.bins8.data() + at;
      }
    }
    // All beams at once: the kernel keeps a block of sums in registers while every
    // beam adds in, and takes the maximum on the way out.
    const float* bel = belief_.Row(it, span.first);
    float* log_lik = scratch_.Row(it, span.first);
    slice_max[it] = wide ? kernels::SumLookups(bins16.data(), rows.data(), beams.size(), entries,
                                               count, bel, log_lik)
                         : kernels::SumLookups(bins8.data(), rows.data(), beams.size(), entries,
                                               count, bel, log_lik);
  });
  const float offset = *std::max_element(slice_max.begin(), slice_max.end());
  if (offset == kNegInf) return UpdateResult{0.0};  // no mass anywhere: unchanged
  // Phase B: Bel ← Bel · exp(log-likelihood − max), and each slice's sum; Bel
  // scaled first by a motion's pending renormalisation (which changes no Bel > 0
  // of phase A).
  const float pending = static_cast<float>(pending_total_ > 0 ? 1.0 / pending_total_ : 1.0);
  ForEachSlice(arena_, n, [&](int it) {
    const Span& span = spans_[it];
    slice_sums_[it] = 0;
    if (span.empty()) return;
    const std::size_t count = span.rows() * stride;
    float* bel = belief_.Row(it, span.first);
    kernels::MultiplyByExp(bel, scratch_.Row(it, span.first), count, offset, pending);
    slice_sums_[it] = kernels::Sum(bel, count);
  });
  pending_total_ = 0;
  const double total = SumSlices();
  Renormalize(total > 0 ? total : 1.0);
  return UpdateResult{total};
}

double CpuBackend::Normalize() {
  const double total = TotalMass();  // applies a pending renormalisation first
  Renormalize(total > 0 ? total : 1.0);
  return total;
}

std::size_t CpuBackend::ArgMax() {
  ApplyPendingScale();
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
  ApplyPendingScale();
  ForEachSlice(arena_, geometry_.ntheta(), [&](int it) {
    const Span& span = spans_[it];
    slice_sums_[it] = span.empty() ? 0.0
                                   : kernels::Sum(belief_.Row(it, span.first),
                                                  span.rows() * geometry_.row_stride());
  });
  return SumSlices();
}

double CpuBackend::Entropy() {
  ApplyPendingScale();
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

double CpuBackend::MixUniform(double epsilon) {
  if (epsilon <= 0) return 1;
  ApplyPendingScale();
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
