#include "engine/vulkan/vulkan_backend.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {
namespace {

// Output slices per workgroup row of motion_theta.comp (its OUTPUTS).
constexpr std::uint32_t kThetaOutputs = 8;

std::uint32_t FloatBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

// Appends kernel `k`'s header (at word 4h) and weights to the plan words.
void PutKernel(std::vector<std::uint32_t>& words, std::size_t h, const ShiftKernel& k) {
  words[4 * h] = static_cast<std::uint32_t>(k.first);
  words[4 * h + 1] = static_cast<std::uint32_t>(k.weights.size());
  words[4 * h + 2] = static_cast<std::uint32_t>(words.size());
  words[4 * h + 3] = 0;
  for (float w : k.weights) words.push_back(FloatBits(w));
}

}  // namespace

bool VulkanBackend::Supports(BackendOp op) const {
  switch (op) {
    case BackendOp::kMotion:
    case BackendOp::kBeams:
    case BackendOp::kNormalize:
    case BackendOp::kEntropy:
    case BackendOp::kExhaustiveEntropy:
      return true;
    case BackendOp::kRangeHistogram:
      return histogram_pipelines_;
  }
  return false;
}

std::string VulkanBackend::Describe() const {
  std::string text = "vulkan " + device_->name();
  text += use_float64_ ? " (f64 reductions)" : " (f32 partials, host f64 sums)";
  if (!device_->is_gpu()) text += " [not a GPU]";
  if (!status_.ok()) text += " [failed: " + status_.error().message + "]";
  return text;
}

bool VulkanBackend::Note(const Status& status) {
  if (!status.ok() && status_.ok()) status_ = status;
  return status.ok();
}

Status VulkanBackend::Upload(const void* data, VkDeviceSize bytes, const VulkanBuffer& dst) {
  const auto* source = static_cast<const std::uint8_t*>(data);
  for (VkDeviceSize done = 0; done < bytes;) {
    const VkDeviceSize part = std::min(bytes - done, staging_buffer_.size());
    std::memcpy(staging_buffer_.mapped(), source + done, part);
    AMLOC_RETURN_IF_ERROR(recorder_.Begin());
    recorder_.Copy(staging_buffer_.handle(), 0, dst.handle(), done, part);
    recorder_.Barrier();
    AMLOC_RETURN_IF_ERROR(Submit());
    done += part;
  }
  return Status();
}

Status VulkanBackend::Download(const VulkanBuffer& src, VkDeviceSize bytes, void* data) {
  auto* target = static_cast<std::uint8_t*>(data);
  for (VkDeviceSize done = 0; done < bytes;) {
    const VkDeviceSize part = std::min(bytes - done, staging_buffer_.size());
    AMLOC_RETURN_IF_ERROR(recorder_.Begin());
    recorder_.Copy(src.handle(), done, staging_buffer_.handle(), 0, part);
    recorder_.Barrier();
    AMLOC_RETURN_IF_ERROR(Submit());
    std::memcpy(target + done, staging_buffer_.mapped(), part);
    done += part;
  }
  return Status();
}

Status VulkanBackend::EnsureParams(std::size_t words) {
  const VkDeviceSize bytes = words * sizeof(std::uint32_t);
  if (bytes <= params_buffer_.size()) return Status();
  Result<VulkanBuffer> bigger = VulkanBuffer::Create(
      *device_, std::max(bytes, 2 * params_buffer_.size()), MemoryKind::kHostVisible);
  if (!bigger.ok()) return bigger.error();
  params_buffer_ = std::move(bigger).value();
  return BindSets(/*allocate=*/false);
}

void VulkanBackend::DispatchGrid(PipelineId id, VkDescriptorSet set, const void* push,
                                 std::uint32_t bytes) {
  recorder_.Dispatch(pipelines_[id], set, push, bytes, grid_push_.groups_x, grid_push_.ntheta);
  recorder_.Barrier();
}

void VulkanBackend::DispatchReduce(PipelineId id, ReduceMode mode) {
  const ReducePush push{partial_count_, mode, 0, 0};
  recorder_.Dispatch(pipelines_[id], sets().belief_in_place, &push, sizeof(push), 1, 1);
  recorder_.Barrier();
}

void VulkanBackend::DispatchScaleFromResult(VkDescriptorSet set) {
  ScalePush push;
  push.grid = grid_push_;
  push.use_result = 1;
  DispatchGrid(kScale, set, &push, sizeof(push));
}

void VulkanBackend::RecordPendingScale() {
  if (pending_scale_ == 1.0f) return;
  ScalePush push;
  push.grid = grid_push_;
  push.factor = pending_scale_;
  DispatchGrid(kScale, sets().belief_in_place, &push, sizeof(push));
  pending_scale_ = 1.0f;
}

Status VulkanBackend::FlushPendingScale() {
  if (pending_scale_ == 1.0f) return Status();
  AMLOC_RETURN_IF_ERROR(recorder_.Begin());
  RecordPendingScale();
  return Submit();
}

double VulkanBackend::HostSumPartials() const {
  const auto* partials = static_cast<const float*>(partials_buffer_.mapped());
  double total = 0;
  for (std::uint32_t i = 0; i < partial_count_; ++i) total += partials[i];
  return total;
}

Status VulkanBackend::ScaleOnHostFactor(double total) {
  ScalePush push;
  push.grid = grid_push_;
  push.factor = total > 0 ? static_cast<float>(1.0 / total) : 1.0f;
  AMLOC_RETURN_IF_ERROR(recorder_.Begin());
  DispatchGrid(kScale, sets().belief_in_place, &push, sizeof(push));
  AMLOC_RETURN_IF_ERROR(Submit());
  timings_.insert(timings_.end(), recorder_.timings().begin(), recorder_.timings().end());
  return Status();
}

Status VulkanBackend::Submit() {
  Status status = recorder_.SubmitAndWait();
  if (setup_done_) ++submissions_;
  if (status.ok() && setup_done_ && submissions_ == options_.fail_at_submission) {
    // Ran, as a real failure may have half done it, yet reported lost.
    return MakeError("vulkan: VK_ERROR_DEVICE_LOST (injected at submission " +
                     std::to_string(submissions_) + " by AMLOC_VULKAN_FAIL_AT)");
  }
  return status;
}

bool VulkanBackend::SubmitTimed() {
  if (!Note(Submit())) return false;
  timings_ = recorder_.timings();
  return true;
}

void VulkanBackend::AfterJournal() {
  if (journal_.size() < kMaxJournal) return;
  GetBelief();
  // A failed download fails the operation: the recovery point stays before it.
  if (!status_.ok()) journal_.DropLast();
}

void VulkanBackend::RecoverInto(FilterBackend& target) const {
  target.SetBelief(host_belief_);
  journal_.Replay(target);
}

ResultBlock VulkanBackend::ReadResult() const {
  ResultBlock block;
  std::memcpy(&block, result_buffer_.mapped(), sizeof(block));
  return block;
}

void VulkanBackend::SetBelief(const Belief& belief) {
  const GridGeometry& g = belief.geometry();
  if (g.nx() != geometry_.nx() || g.ny() != geometry_.ny() || g.ntheta() != geometry_.ntheta()) {
    throw std::invalid_argument(
        "VulkanBackend::SetBelief: the belief's geometry is not the grid's");
  }
  // A failed backend keeps its recovery point.
  if (!status_.ok()) return;
  if (&belief != &host_belief_)
    std::memcpy(host_belief_.data(), belief.data(), geometry_.padded_size() * sizeof(float));
  host_valid_ = true;
  journal_.Clear();
  pending_scale_ = 1.0f;
  Note(Upload(host_belief_.data(), geometry_.padded_size() * sizeof(float), belief_buffer()));
}

const Belief& VulkanBackend::GetBelief() {
  if (!host_valid_ && status_.ok() && Note(FlushPendingScale())) {
    // A download in one staging chunk copies nothing unless it succeeded; one in
    // several goes through a spare belief, so a failure keeps the recovery point.
    const VkDeviceSize bytes = geometry_.padded_size() * sizeof(float);
    const bool chunked = bytes > staging_buffer_.size();
    if (chunked && download_.geometry().padded_size() == 0) download_ = Belief(geometry_);
    Belief& target = chunked ? download_ : host_belief_;
    if (Note(Download(belief_buffer(), bytes, target.data()))) {
      if (chunked) std::swap(host_belief_, download_);
      host_valid_ = true;
      journal_.Clear();
    }
  }
  return host_belief_;
}

UpdateResult VulkanBackend::ApplyMotion(const MotionPlan& plan) {
  if (plan.identity) return UpdateResult{1.0};
  if (!status_.ok()) return UpdateResult{0.0};
  const std::size_t n = static_cast<std::size_t>(geometry_.ntheta());
  if (plan.x_kernels.size() != n || plan.y_kernels.size() != n) {
    throw std::invalid_argument("VulkanBackend::ApplyMotion: the plan is not the grid's");
  }
  std::vector<std::uint32_t> words(4 * (2 * n + 1), 0);
  for (std::size_t it = 0; it < n; ++it) PutKernel(words, it, plan.y_kernels[it]);
  for (std::size_t it = 0; it < n; ++it) PutKernel(words, n + it, plan.x_kernels[it]);
  PutKernel(words, 2 * n, plan.theta);
  if (!Note(EnsureParams(words.size()))) return UpdateResult{0.0};
  std::memcpy(params_buffer_.mapped(), words.data(), words.size() * sizeof(std::uint32_t));

  timings_.clear();
  host_valid_ = false;
  if (!Note(recorder_.Begin())) return UpdateResult{0.0};
  RecordPendingScale();
  const GridSets& passes = sets();
  DispatchGrid(kMotionY, passes.belief_to_scratch, &grid_push_, sizeof(grid_push_));
  DispatchGrid(kMotionX, passes.scratch_to_belief, &grid_push_, sizeof(grid_push_));
  // motion_theta.comp mixes kThetaOutputs output slices per workgroup row.
  recorder_.Dispatch(pipelines_[kMotionTheta], passes.belief_to_scratch, &grid_push_,
                     sizeof(grid_push_), grid_push_.groups_x,
                     (grid_push_.ntheta + kThetaOutputs - 1) / kThetaOutputs);
  recorder_.Barrier();
  if (use_float64_) DispatchReduce(kReduceSum, kReduceNormalize);
  if (!SubmitTimed()) return UpdateResult{0.0};
  belief_at_ = 1 - belief_at_;  // the θ pass's output is the belief now
  const double total = use_float64_ ? ReadResult().total : HostSumPartials();
  // Only a factor above ½ waits: rounded to nearest it turns no positive cell into
  // 0, so the sensor update's Bel > 0 test sees the cells the reference's does.
  if (total > 0 && total < 2) {
    pending_scale_ = static_cast<float>(1.0 / total);
  } else if (!Note(ScaleOnHostFactor(total))) {
    return UpdateResult{0.0};
  }
  journal_.AddMotion(plan);
  AfterJournal();
  return UpdateResult{total};
}

UpdateResult VulkanBackend::ApplyBeams(const std::vector<BeamLikelihood>& beams) {
  if (beams.empty()) return UpdateResult{1.0};
  if (!status_.ok()) return UpdateResult{0.0};
  const int n = geometry_.ntheta();
  const std::size_t num_bins = static_cast<std::size_t>(tables_->binning.num_bins());
  const std::size_t count = beams.size();
  std::vector<std::uint32_t> words(2 * count, 0);
  words.reserve(2 * count + count * num_bins);
  for (std::size_t b = 0; b < count; ++b) {
    const BeamLikelihood& beam = beams[b];
    if (beam.table < 0 || beam.table >= static_cast<int>(table_buffers_.size())) {
      throw std::out_of_range("VulkanBackend::ApplyBeams: no range table " +
                              std::to_string(beam.table));
    }
    words[2 * b] = static_cast<std::uint32_t>(((beam.offset % n) + n) % n);
    words[2 * b + 1] = static_cast<std::uint32_t>(words.size());
    for (std::size_t i = 0; i < num_bins; ++i) words.push_back(FloatBits(beam.log_likelihood[i]));
  }
  if (!Note(EnsureParams(words.size()))) return UpdateResult{0.0};
  std::memcpy(params_buffer_.mapped(), words.data(), words.size() * sizeof(std::uint32_t));

  timings_.clear();
  host_valid_ = false;
  if (!Note(recorder_.Begin())) return UpdateResult{0.0};
  // One log-likelihood pass per run of consecutive beams on one table, so the
  // per-cell sum keeps the beams' order.
  for (std::size_t first = 0; first < count;) {
    std::size_t last = first + 1;
    while (last < count && beams[last].table == beams[first].table) ++last;
    const int table = beams[first].table;
    BeamPush push;
    push.grid = grid_push_;
    push.first_beam = static_cast<std::uint32_t>(first);
    push.beam_count = static_cast<std::uint32_t>(last - first);
    push.num_bins = static_cast<std::uint32_t>(num_bins);
    push.accumulate = first > 0 ? 1 : 0;
    const PipelineId id = tables_->tables[table].wide() ? kBeamLoglik16 : kBeamLoglik8;
    DispatchGrid(id, sets().tables[table], &push, sizeof(push));
    first = last;
  }
  DispatchReduce(kReduceMax, kReduceNormalize);
  // The motion's pending renormalisation is applied in the same pass.
  ScalePush apply;
  apply.grid = grid_push_;
  apply.factor = pending_scale_;
  pending_scale_ = 1.0f;
  DispatchGrid(kBeamApply, sets().scratch_to_belief, &apply, sizeof(apply));
  if (use_float64_) {
    DispatchReduce(kReduceSum, kReduceBeams);
    DispatchScaleFromResult(sets().belief_in_place);
  }
  if (!SubmitTimed()) return UpdateResult{0.0};
  const ResultBlock result = ReadResult();
  double total = 0;  // stays 0 where no likelihood was finite: the belief is unchanged
  if (std::isfinite(result.max_value)) {
    if (use_float64_) {
      total = result.total;
    } else {
      total = HostSumPartials();
      if (!Note(ScaleOnHostFactor(total))) return UpdateResult{0.0};
    }
  }
  journal_.AddBeams(beams, static_cast<int>(num_bins));
  AfterJournal();
  return UpdateResult{total};
}

double VulkanBackend::Normalize() {
  if (!status_.ok()) return 0.0;
  timings_.clear();
  host_valid_ = false;
  if (!Note(recorder_.Begin())) return 0.0;
  RecordPendingScale();
  DispatchGrid(kSum, sets().belief_in_place, &grid_push_, sizeof(grid_push_));
  if (use_float64_) {
    DispatchReduce(kReduceSum, kReduceNormalize);
    DispatchScaleFromResult(sets().belief_in_place);
  }
  if (!SubmitTimed()) return 0.0;
  double total = 0;
  if (use_float64_) {
    total = ReadResult().total;
  } else {
    total = HostSumPartials();
    if (!Note(ScaleOnHostFactor(total))) return 0.0;
  }
  journal_.AddNormalize();
  AfterJournal();
  return total;
}

double VulkanBackend::Entropy() {
  if (!status_.ok()) return 0.0;
  timings_.clear();
  if (!Note(recorder_.Begin())) return 0.0;
  RecordPendingScale();
  DispatchGrid(kEntropy, sets().belief_in_place, &grid_push_, sizeof(grid_push_));
  if (use_float64_) DispatchReduce(kReduceSum, kReduceEntropy);
  if (!SubmitTimed()) return 0.0;
  return use_float64_ ? ReadResult().entropy : HostSumPartials();
}

}  // namespace amloc::vulkan
