#include "engine/backend/reference_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/backend/host_belief_ops.h"
#include "kernels/belief_kernels.h"

namespace amloc {

ReferenceBackend::ReferenceBackend(std::shared_ptr<const RangeTableSet> tables,
                                   const AlignedBuffer<std::uint8_t>& free_mask)
    : tables_(std::move(tables)),
      free_mask_(free_mask),
      geometry_(tables_->geometry),
      belief_(geometry_) {}

UpdateResult ReferenceBackend::ApplyMotion(const MotionPlan& plan) {
  if (plan.identity) return UpdateResult{1.0};
  const GridGeometry& g = geometry_;
  const int n = g.ntheta(), ny = g.ny(), nx = g.nx();
  Belief shifted(g);
  std::vector<float> column(static_cast<std::size_t>(nx) * ny);
  for (int it = 0; it < n; ++it) {
    // y: column[iy][ix] = Σ_j w_j · Bel[it][iy − (first + j)][ix]
    const ShiftKernel& ky = plan.y_kernels[it];
    std::fill(column.begin(), column.end(), 0.0f);
    for (int iy = 0; iy < ny; ++iy) {
      for (std::size_t j = 0; j < ky.weights.size(); ++j) {
        const int src = iy - ky.first - static_cast<int>(j);
        if (src < 0 || src >= ny) continue;
        for (int ix = 0; ix < nx; ++ix)
          column[iy * nx + ix] += ky.weights[j] * belief_.At(it, src, ix);
      }
    }
    // x: shifted[it][iy][ix] = Σ_j w_j · column[iy][ix − (first + j)]
    const ShiftKernel& kx = plan.x_kernels[it];
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        float value = 0;
        for (std::size_t j = 0; j < kx.weights.size(); ++j) {
          const int src = ix - kx.first - static_cast<int>(j);
          if (src >= 0 && src < nx) value += kx.weights[j] * column[iy * nx + src];
        }
        shifted.At(it, iy, ix) = value;
      }
    }
  }
  // θ: Bel[it] = Σ_j w_j · shifted[it − (first + j) mod n], then zero on non-free cells.
  double total = 0;
  for (int it = 0; it < n; ++it) {
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        float value = 0;
        for (std::size_t j = 0; j < plan.theta.weights.size(); ++j) {
          const int src = ((it - plan.theta.first - static_cast<int>(j)) % n + n) % n;
          value += plan.theta.weights[j] * shifted.At(src, iy, ix);
        }
        if (free_mask_[iy * g.row_stride() + ix] == 0) value = 0;
        belief_.At(it, iy, ix) = value;
        total += value;
      }
    }
  }
  if (total > 0) Normalize();
  return UpdateResult{total};
}

UpdateResult ReferenceBackend::ApplyBeams(const std::vector<BeamLikelihood>& beams) {
  if (beams.empty()) return UpdateResult{1.0};
  const GridGeometry& g = geometry_;
  const int n = g.ntheta();
  std::vector<float> log_likelihood(g.padded_size(), 0.0f);
  float best = -std::numeric_limits<float>::infinity();
  for (int it = 0; it < n; ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const std::size_t at = g.Index(it, iy, ix);
        float sum = 0;
        for (const BeamLikelihood& beam : beams) {
          const RangeTable& table = tables_->tables[beam.table];
          sum += beam.log_likelihood[table.BinAt(g.Index((it + beam.offset) % n, iy, ix))];
        }
        log_likelihood[at] = sum;
        if (belief_.data()[at] > 0 && sum > best) best = sum;
      }
    }
  }
  if (!std::isfinite(best)) return UpdateResult{0.0};
  double total = 0;
  for (int it = 0; it < n; ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        float& bel = belief_.At(it, iy, ix);
        // Clamped as MultiplyByExp is: a cell without mass whose log-likelihood is
        // above `best` stays 0, not 0 · inf = NaN.
        bel *= std::exp(std::min(log_likelihood[g.Index(it, iy, ix)] - best, 0.0f));
        if (bel < kernels::kFlushToZero) bel = 0;
        total += bel;
      }
    }
  }
  if (total > 0) Normalize();
  return UpdateResult{total};
}

double ReferenceBackend::Normalize() {
  const GridGeometry& g = geometry_;
  double total = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) total += belief_.At(it, iy, ix);
    }
  }
  if (total <= 0) return total;
  const float factor = static_cast<float>(1.0 / total);
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) belief_.At(it, iy, ix) *= factor;
    }
  }
  return total;
}

double ReferenceBackend::Entropy() {
  const GridGeometry& g = geometry_;
  double entropy = 0;
  for (int it = 0; it < g.ntheta(); ++it) {
    for (int iy = 0; iy < g.ny(); ++iy) {
      for (int ix = 0; ix < g.nx(); ++ix) {
        const double p = belief_.At(it, iy, ix);
        if (p > 0) entropy -= p * std::log(p);
      }
    }
  }
  return entropy;
}

double ReferenceBackend::MixUniform(double epsilon) {
  return HostMixUniform(belief_, epsilon, free_mask_.data());
}

std::vector<std::vector<double>> ReferenceBackend::RangeHistograms(const RangeTable& table,
                                                                   const std::vector<int>& offsets,
                                                                   int num_bins) {
  return HostRangeHistograms(belief_, table, offsets, num_bins);
}

double ReferenceBackend::ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                                   const std::vector<double>& likelihood,
                                                   int num_bins) {
  return HostExhaustiveExpectedEntropy(belief_, table, offset, likelihood, num_bins);
}

}  // namespace amloc
