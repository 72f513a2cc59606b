// The expected-entropy operations of the Vulkan backend: the exact method's range
// histograms (range_histogram.comp, histogram_reduce.comp) and the exhaustive sum
// (exhaustive_entropy.comp, reduce_rows.comp), over the range tables already on
// the device for the sensor update.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/backend/host_belief_ops.h"
#include "engine/vulkan/vk_status.h"
#include "engine/vulkan/vulkan_backend.h"

namespace amloc::vulkan {
namespace {

// Returns the offset in [0, n).
std::uint32_t WrapOffset(int offset, int n) {
  return static_cast<std::uint32_t>(((offset % n) + n) % n);
}

}  // namespace

int VulkanBackend::TableIndex(const RangeTable& table) const {
  for (std::size_t t = 0; t < tables_->tables.size(); ++t) {
    if (&tables_->tables[t] == &table) return static_cast<int>(t);
  }
  return -1;
}

Result<double> VulkanBackend::DeviceTotal() {
  AMLOC_RETURN_IF_ERROR(recorder_.Begin());
  RecordPendingScale();
  DispatchGrid(kSum, sets().belief_in_place, &grid_push_, sizeof(grid_push_));
  if (use_float64_) DispatchReduce(kReduceSum, kReduceNormalize);
  AMLOC_RETURN_IF_ERROR(Submit());
  timings_.insert(timings_.end(), recorder_.timings().begin(), recorder_.timings().end());
  return use_float64_ ? ReadResult().total : HostSumPartials();
}

double VulkanBackend::TotalMass() {
  if (!status_.ok()) return 0.0;
  timings_.clear();
  Result<double> total = DeviceTotal();
  if (!Note(total.ok() ? Status() : Status(total.error()))) return 0.0;
  return total.value();
}

std::size_t VulkanBackend::ArgMax() { return PeakIndex(GetBelief()); }

double VulkanBackend::MixUniform(double epsilon) {
  if (epsilon <= 0) return 1;
  Belief mixed = GetBelief();
  const double total = HostMixUniform(mixed, epsilon, host_free_mask_.data());
  SetBelief(mixed);
  return total;
}

std::vector<std::vector<double>> VulkanBackend::RangeHistograms(const RangeTable& table,
                                                                const std::vector<int>& offsets,
                                                                int num_bins) {
  const int t = TableIndex(table);
  const int n = geometry_.ntheta();
  // Words of scratch one offset needs: ntheta slice histograms and the sum.
  const std::size_t words_per_offset = (static_cast<std::size_t>(n) + 1) * 2 * num_bins;
  const std::size_t batch =
      num_bins > 0 ? geometry_.padded_size() / words_per_offset : 0;  // offsets per pass
  if (t < 0 || !histogram_pipelines_ || num_bins <= 0 || num_bins > tables_->binning.num_bins() ||
      batch == 0) {
    return HostRangeHistograms(GetBelief(), table, offsets, num_bins);
  }
  std::vector<std::vector<double>> histograms;
  const std::vector<std::vector<double>> zeros(offsets.size(), std::vector<double>(num_bins, 0.0));
  if (!status_.ok()) return zeros;
  timings_.clear();
  Result<double> total = DeviceTotal();
  if (!Note(total.ok() ? Status() : Status(total.error()))) return zeros;
  if (!(total.value() > 0) || !std::isfinite(total.value())) return zeros;
  for (std::size_t first = 0; first < offsets.size(); first += batch) {
    const std::vector<int> part(offsets.begin() + first,
                                offsets.begin() + std::min(offsets.size(), first + batch));
    if (!Note(HistogramBatch(t, part, num_bins, total.value(), histograms))) return zeros;
  }
  return histograms;
}

Status VulkanBackend::HistogramBatch(int table, const std::vector<int>& offsets, int num_bins,
                                     double total, std::vector<std::vector<double>>& out) {
  const int n = geometry_.ntheta();
  const std::uint32_t count = static_cast<std::uint32_t>(offsets.size());
  const std::uint32_t bins = static_cast<std::uint32_t>(num_bins);
  // Fixed point 2^k with Σ Bel·2^k ≤ 2^61 (total < 2^e); k within float's range.
  int e = 0;
  std::frexp(total, &e);
  const int k = std::clamp(61 - e, -100, 120);
  AMLOC_RETURN_IF_ERROR(EnsureParams(count));
  auto* words = static_cast<std::uint32_t*>(params_buffer_.mapped());
  for (std::uint32_t o = 0; o < count; ++o) words[o] = WrapOffset(offsets[o], n);

  HistogramPush push;
  push.grid = grid_push_;
  push.num_bins = bins;
  push.offset_count = count;
  push.scale = std::ldexp(1.0f, k);
  const VkDeviceSize sums_at = static_cast<VkDeviceSize>(count) * n * bins * 2 * 4;
  const VkDeviceSize sums_bytes = static_cast<VkDeviceSize>(count) * bins * 2 * 4;
  const PipelineId id = tables_->tables[table].wide() ? kRangeHistogram16 : kRangeHistogram8;
  const std::uint32_t wg = options_.workgroup_size;
  AMLOC_RETURN_IF_ERROR(recorder_.Begin());
  recorder_.Dispatch(pipelines_[id], sets().tables[table], &push, sizeof(push), count,
                     static_cast<std::uint32_t>(n));
  recorder_.Barrier();
  recorder_.Dispatch(pipelines_[kHistogramReduce], sets().tables[table], &push, sizeof(push),
                     (count * bins + wg - 1) / wg, 1);
  recorder_.Barrier();
  recorder_.Copy(scratch_buffer().handle(), sums_at, staging_buffer_.handle(), 0, sums_bytes);
  recorder_.Barrier();
  AMLOC_RETURN_IF_ERROR(Submit());
  timings_.insert(timings_.end(), recorder_.timings().begin(), recorder_.timings().end());
  const auto* sums = static_cast<const std::uint32_t*>(staging_buffer_.mapped());
  for (std::uint32_t o = 0; o < count; ++o) {
    std::vector<double> histogram(bins);
    for (std::uint32_t d = 0; d < bins; ++d) {
      const std::size_t at = 2 * (static_cast<std::size_t>(o) * bins + d);
      const std::uint64_t fixed = (static_cast<std::uint64_t>(sums[at + 1]) << 32) | sums[at];
      histogram[d] = std::ldexp(static_cast<double>(fixed), -k);
    }
    out.push_back(std::move(histogram));
  }
  return Status();
}

double VulkanBackend::ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                                const std::vector<double>& likelihood,
                                                int num_bins) {
  const int t = TableIndex(table);
  const std::size_t bins = num_bins > 0 ? static_cast<std::size_t>(num_bins) : 0;
  const std::size_t groups = partial_count_;
  const VkDeviceSize word = use_float64_ ? sizeof(double) : sizeof(float);
  // Scratch: p(s) and H(Bel_s), then the partials of `batch` readings per dispatch.
  const std::size_t scratch_words = scratch_buffer().size() / word;
  const std::size_t batch =
      scratch_words > 2 * bins ? std::min(bins, (scratch_words - 2 * bins) / groups) : 0;
  if (t < 0 || bins == 0 || num_bins > tables_->binning.num_bins() ||
      likelihood.size() < bins * bins || batch == 0) {
    return HostExhaustiveExpectedEntropy(GetBelief(), table, offset, likelihood, num_bins);
  }
  if (!status_.ok()) return 0.0;
  timings_.clear();
  Result<double> total = DeviceTotal();
  if (!Note(total.ok() ? Status() : Status(total.error()))) return 0.0;
  if (!(total.value() > 0)) return 0.0;

  // params: T, then P(s | d), as doubles (two words each) or floats.
  std::vector<std::uint32_t> words;
  auto put = [&](double value) {
    if (use_float64_) {
      std::uint32_t two[2];
      std::memcpy(two, &value, sizeof(two));
      words.push_back(two[0]);
      words.push_back(two[1]);
    } else {
      const float f = static_cast<float>(value);
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof(bits));
      words.push_back(bits);
    }
  };
  put(total.value());
  for (std::size_t i = 0; i < bins * bins; ++i) put(likelihood[i]);
  if (!Note(EnsureParams(words.size()))) return 0.0;
  std::memcpy(params_buffer_.mapped(), words.data(), words.size() * sizeof(std::uint32_t));

  const std::uint32_t s_total = static_cast<std::uint32_t>(bins);
  const std::uint32_t g_count = static_cast<std::uint32_t>(groups);
  ExhaustivePush push;
  push.grid = grid_push_;
  push.num_bins = s_total;
  push.groups = g_count;
  push.offset = WrapOffset(offset, geometry_.ntheta());
  const PipelineId id = table.wide() ? kExhaustive16 : kExhaustive8;
  const VkDescriptorSet set = sets().tables[t];
  if (!Note(recorder_.Begin())) return 0.0;
  // Every p(s) first (the entropy pass divides by it), then every H(Bel_s).
  for (std::uint32_t pass : {kPassEvidence, kPassEntropy}) {
    for (std::uint32_t first = 0; first < s_total; first += static_cast<std::uint32_t>(batch)) {
      push.pass = pass;
      push.s_first = first;
      push.s_count = std::min<std::uint32_t>(static_cast<std::uint32_t>(batch), s_total - first);
      DispatchGrid(id, set, &push, sizeof(push));
      const RowsPush rows{g_count, 2 * s_total, (pass == kPassEvidence ? 0 : s_total) + first, 0};
      recorder_.Dispatch(pipelines_[kReduceRows], set, &rows, sizeof(rows), push.s_count, 1);
      recorder_.Barrier();
    }
  }
  recorder_.Copy(scratch_buffer().handle(), 0, staging_buffer_.handle(), 0, 2 * bins * word);
  recorder_.Barrier();
  if (!Note(Submit())) return 0.0;
  timings_.insert(timings_.end(), recorder_.timings().begin(), recorder_.timings().end());

  auto read = [&](std::size_t i) -> double {
    if (use_float64_) return static_cast<const double*>(staging_buffer_.mapped())[i];
    return static_cast<const float*>(staging_buffer_.mapped())[i];
  };
  double expected = 0;
  for (std::size_t s = 0; s < bins; ++s) {
    const double p_s = read(s);
    if (p_s > 0) expected += p_s * read(bins + s);
  }
  return expected;
}

}  // namespace amloc::vulkan
