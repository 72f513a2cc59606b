#include "engine/vulkan/vulkan_backend.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/vulkan/vk_status.h"

namespace amloc::vulkan {
namespace {

// Largest staging buffer (bytes); bigger transfers go in chunks.
constexpr VkDeviceSize kMaxStagingBytes = 64ull << 20;
// Dispatches a submission can time.
constexpr std::uint32_t kMaxTimedDispatches = 256;

VkDeviceSize RoundUp4(VkDeviceSize bytes) { return (bytes + 3) / 4 * 4; }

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

Result<std::unique_ptr<VulkanBackend>> VulkanBackend::Create(
    std::shared_ptr<const RangeTableSet> tables, const AlignedBuffer<std::uint8_t>& free_mask,
    const VulkanBackendOptions& options) {
  std::unique_ptr<VulkanBackend> backend(new VulkanBackend());
  const Status status = backend->Init(std::move(tables), free_mask, options);
  if (!status.ok()) return status.error();
  return backend;
}

VulkanBackend::~VulkanBackend() = default;

Status VulkanBackend::Init(std::shared_ptr<const RangeTableSet> tables,
                           const AlignedBuffer<std::uint8_t>& free_mask,
                           const VulkanBackendOptions& options) {
  tables_ = std::move(tables);
  geometry_ = tables_->geometry;
  options_ = options;
  const std::uint32_t wg = options.workgroup_size, items = options.items_per_thread;
  if (wg == 0 || (wg & (wg - 1)) != 0 || items == 0) {
    return MakeError("vulkan: workgroup size must be a power of two and items positive");
  }
  Result<std::shared_ptr<VulkanDevice>> device = VulkanDevice::Create(options.device);
  if (!device.ok()) return device.error();
  device_ = std::move(device).value();
  const VkPhysicalDeviceLimits& limits = device_->properties().limits;
  if (wg > limits.maxComputeWorkGroupInvocations || wg > limits.maxComputeWorkGroupSize[0]) {
    return MakeError("vulkan: workgroup size " + std::to_string(wg) + " exceeds the device's");
  }
  use_float64_ = device_->float64() && !options.force_float_partials;

  const int n = geometry_.ntheta();
  const VkDeviceSize grid_bytes = geometry_.padded_size() * sizeof(float);
  VkDeviceSize largest = grid_bytes;
  for (const RangeTable& table : tables_->tables) {
    largest = std::max<VkDeviceSize>(largest,
                                     table.wide() ? table.bins16.size() * 2 : table.bins8.size());
  }
  if (largest > device_->max_storage_buffer_range()) {
    return MakeError("vulkan: the grid needs " + std::to_string(largest) +
                     "-byte buffers; the device binds at most " +
                     std::to_string(device_->max_storage_buffer_range()));
  }
  if (free_mask.size() < geometry_.slice_stride()) {
    return MakeError("vulkan: the free mask is smaller than one slice");
  }
  host_free_mask_ = free_mask;
  const std::uint64_t chunk = static_cast<std::uint64_t>(wg) * items;
  const std::uint64_t groups_x = (geometry_.slice_stride() + chunk - 1) / chunk;
  if (groups_x > limits.maxComputeWorkGroupCount[0] ||
      static_cast<std::uint64_t>(n) > limits.maxComputeWorkGroupCount[1]) {
    return MakeError("vulkan: the grid needs more workgroups than the device dispatches");
  }
  grid_push_.nx = static_cast<std::uint32_t>(geometry_.nx());
  grid_push_.ny = static_cast<std::uint32_t>(geometry_.ny());
  grid_push_.ntheta = static_cast<std::uint32_t>(n);
  grid_push_.row_stride = static_cast<std::uint32_t>(geometry_.row_stride());
  grid_push_.slice_stride = static_cast<std::uint32_t>(geometry_.slice_stride());
  grid_push_.groups_x = static_cast<std::uint32_t>(groups_x);
  grid_push_.step_rows = wg / grid_push_.row_stride;
  grid_push_.step_cols = wg % grid_push_.row_stride;
  partial_count_ = static_cast<std::uint32_t>(groups_x * n);

  // Buffers.
  auto make = [&](VulkanBuffer* out, VkDeviceSize bytes, MemoryKind kind) -> Status {
    Result<VulkanBuffer> buffer = VulkanBuffer::Create(*device_, RoundUp4(bytes), kind);
    if (!buffer.ok()) return buffer.error();
    *out = std::move(buffer).value();
    return Status();
  };
  AMLOC_RETURN_IF_ERROR(make(&belief_buffer_, grid_bytes, MemoryKind::kDeviceLocal));
  AMLOC_RETURN_IF_ERROR(make(&scratch_buffer_, grid_bytes, MemoryKind::kDeviceLocal));
  AMLOC_RETURN_IF_ERROR(make(&mask_buffer_, free_mask.size(), MemoryKind::kDeviceLocal));
  table_buffers_.resize(tables_->tables.size());
  for (std::size_t t = 0; t < tables_->tables.size(); ++t) {
    const RangeTable& table = tables_->tables[t];
    const VkDeviceSize bytes = table.wide() ? table.bins16.size() * 2 : table.bins8.size();
    AMLOC_RETURN_IF_ERROR(
        make(&table_buffers_[t], std::max<VkDeviceSize>(bytes, 4), MemoryKind::kDeviceLocal));
  }
  // Float partials are summed on the host, so they live in host-visible memory.
  AMLOC_RETURN_IF_ERROR(make(&partials_buffer_, partial_count_ * sizeof(double),
                             use_float64_ ? MemoryKind::kDeviceLocal : MemoryKind::kHostVisible));
  AMLOC_RETURN_IF_ERROR(
      make(&maxima_buffer_, partial_count_ * sizeof(float), MemoryKind::kDeviceLocal));
  AMLOC_RETURN_IF_ERROR(make(&params_buffer_, 64 << 10, MemoryKind::kHostVisible));
  AMLOC_RETURN_IF_ERROR(make(&result_buffer_, sizeof(ResultBlock), MemoryKind::kHostVisible));
  AMLOC_RETURN_IF_ERROR(
      make(&staging_buffer_, std::min(largest, kMaxStagingBytes), MemoryKind::kHostVisible));

  // Pipelines.
  Result<PipelineLayout> layout = PipelineLayout::Create(
      device_->handle(), 3 + static_cast<std::uint32_t>(table_buffers_.size()));
  if (!layout.ok()) return layout.error();
  layout_ = std::move(layout).value();
  const std::string variant = use_float64_ ? "_f64" : "_f32";
  const std::uint32_t num_bins = static_cast<std::uint32_t>(tables_->binning.num_bins());
  // The histogram's shared array: two words per bin.
  histogram_pipelines_ = 8ull * num_bins <= limits.maxComputeSharedMemorySize;
  struct Spec {
    PipelineId id;
    std::string name;
    std::uint32_t bin_bytes;
  };
  const std::vector<Spec> specs = {
      {kMotionY, "motion_y", 1},
      {kMotionX, "motion_x", 1},
      {kMotionTheta, "motion_theta" + variant, 1},
      {kBeamLoglik8, "beam_loglik", 1},
      {kBeamLoglik16, "beam_loglik", 2},
      {kReduceMax, "reduce_max", 1},
      {kBeamApply, "beam_apply" + variant, 1},
      {kSum, "sum" + variant, 1},
      {kEntropy, "entropy" + variant, 1},
      {kReduceSum, "reduce_sum_f64", 1},
      {kScale, "scale", 1},
      {kRangeHistogram8, "range_histogram", 1},
      {kRangeHistogram16, "range_histogram", 2},
      {kHistogramReduce, "histogram_reduce", 1},
      {kExhaustive8, "exhaustive_entropy" + variant, 1},
      {kExhaustive16, "exhaustive_entropy" + variant, 2},
      {kReduceRows, "reduce_rows" + variant, 1},
  };
  pipelines_.resize(kPipelineCount);
  for (const Spec& spec : specs) {
    if (spec.id == kReduceSum && !use_float64_) continue;  // the host sums instead
    const bool histogram =
        spec.id == kRangeHistogram8 || spec.id == kRangeHistogram16 || spec.id == kHistogramReduce;
    if (histogram && !histogram_pipelines_) continue;  // the host default runs instead
    Result<ComputePipeline> pipeline =
        ComputePipeline::Create(device_->handle(), layout_, spec.name,
                                SpecConstants{wg, items, spec.bin_bytes, std::max(num_bins, 1u)});
    if (!pipeline.ok()) return pipeline.error();
    pipelines_[spec.id] = std::move(pipeline).value();
  }

  // Descriptor sets.
  auto bindings = [&](VkBuffer src, VkBuffer dst, VkBuffer bytes) {
    return BindingBuffers{src,
                          dst,
                          bytes,
                          params_buffer_.handle(),
                          partials_buffer_.handle(),
                          maxima_buffer_.handle(),
                          result_buffer_.handle()};
  };
  auto allocate = [&](VkDescriptorSet* out, const BindingBuffers& buffers) -> Status {
    Result<VkDescriptorSet> set = layout_.AllocateSet(buffers);
    if (!set.ok()) return set.error();
    *out = set.value();
    return Status();
  };
  const VkBuffer bel = belief_buffer_.handle(), scr = scratch_buffer_.handle(),
                 mask = mask_buffer_.handle();
  AMLOC_RETURN_IF_ERROR(allocate(&set_belief_to_scratch_, bindings(bel, scr, mask)));
  AMLOC_RETURN_IF_ERROR(allocate(&set_scratch_to_belief_, bindings(scr, bel, mask)));
  AMLOC_RETURN_IF_ERROR(allocate(&set_belief_in_place_, bindings(bel, bel, mask)));
  table_sets_.resize(table_buffers_.size());
  for (std::size_t t = 0; t < table_buffers_.size(); ++t) {
    AMLOC_RETURN_IF_ERROR(
        allocate(&table_sets_[t], bindings(bel, scr, table_buffers_[t].handle())));
  }

  Result<CommandRecorder> recorder = CommandRecorder::Create(*device_, kMaxTimedDispatches);
  if (!recorder.ok()) return recorder.error();
  recorder_ = std::move(recorder).value();
  recorder_.set_profiling(options.profile);

  // Uploads: mask, tables, an empty belief.
  AMLOC_RETURN_IF_ERROR(Upload(free_mask.data(), free_mask.size(), mask_buffer_));
  for (std::size_t t = 0; t < tables_->tables.size(); ++t) {
    const RangeTable& table = tables_->tables[t];
    if (table.wide()) {
      AMLOC_RETURN_IF_ERROR(
          Upload(table.bins16.data(), table.bins16.size() * 2, table_buffers_[t]));
    } else if (table.bins8.size() > 0) {
      AMLOC_RETURN_IF_ERROR(Upload(table.bins8.data(), table.bins8.size(), table_buffers_[t]));
    }
  }
  host_belief_ = Belief(geometry_);
  AMLOC_RETURN_IF_ERROR(Upload(host_belief_.data(), grid_bytes, belief_buffer_));
  host_valid_ = true;
  setup_done_ = true;  // the fault-injection hook counts from here
  return Status();
}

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
  auto rebind = [&](VkDescriptorSet set, VkBuffer src, VkBuffer dst, VkBuffer data) {
    layout_.WriteSet(
        set, BindingBuffers{src, dst, data, params_buffer_.handle(), partials_buffer_.handle(),
                            maxima_buffer_.handle(), result_buffer_.handle()});
  };
  const VkBuffer bel = belief_buffer_.handle(), scr = scratch_buffer_.handle(),
                 mask = mask_buffer_.handle();
  rebind(set_belief_to_scratch_, bel, scr, mask);
  rebind(set_scratch_to_belief_, scr, bel, mask);
  rebind(set_belief_in_place_, bel, bel, mask);
  for (std::size_t t = 0; t < table_sets_.size(); ++t) {
    rebind(table_sets_[t], bel, scr, table_buffers_[t].handle());
  }
  return Status();
}

void VulkanBackend::DispatchGrid(PipelineId id, VkDescriptorSet set, const void* push,
                                 std::uint32_t bytes) {
  recorder_.Dispatch(pipelines_[id], set, push, bytes, grid_push_.groups_x, grid_push_.ntheta);
  recorder_.Barrier();
}

void VulkanBackend::DispatchReduce(PipelineId id, ReduceMode mode) {
  const ReducePush push{partial_count_, mode, 0, 0};
  recorder_.Dispatch(pipelines_[id], set_belief_in_place_, &push, sizeof(push), 1, 1);
  recorder_.Barrier();
}

void VulkanBackend::DispatchScaleFromResult(VkDescriptorSet set) {
  ScalePush push;
  push.grid = grid_push_;
  push.use_result = 1;
  DispatchGrid(kScale, set, &push, sizeof(push));
}

double VulkanBackend::HostSumPartials() const {
  const auto* partials = static_cast<const float*>(partials_buffer_.mapped());
  double total = 0;
  for (std::uint32_t i = 0; i < partial_count_; ++i) total += partials[i];
  return total;
}

Status VulkanBackend::ScaleOnHostFactor(VkDescriptorSet set, double total) {
  ScalePush push;
  push.grid = grid_push_;
  push.factor = total > 0 ? static_cast<float>(1.0 / total) : 1.0f;
  AMLOC_RETURN_IF_ERROR(recorder_.Begin());
  DispatchGrid(kScale, set, &push, sizeof(push));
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
  std::memcpy(host_belief_.data(), belief.data(), geometry_.padded_size() * sizeof(float));
  host_valid_ = true;
  journal_.Clear();
  Note(Upload(host_belief_.data(), geometry_.padded_size() * sizeof(float), belief_buffer_));
}

const Belief& VulkanBackend::GetBelief() {
  if (!host_valid_ && status_.ok()) {
    // A download in one staging chunk copies nothing unless it succeeded; one in
    // several goes through a spare belief, so a failure keeps the recovery point.
    const VkDeviceSize bytes = geometry_.padded_size() * sizeof(float);
    const bool chunked = bytes > staging_buffer_.size();
    if (chunked && download_.geometry().padded_size() == 0) download_ = Belief(geometry_);
    Belief& target = chunked ? download_ : host_belief_;
    if (Note(Download(belief_buffer_, bytes, target.data()))) {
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
  DispatchGrid(kMotionY, set_belief_to_scratch_, &grid_push_, sizeof(grid_push_));
  DispatchGrid(kMotionX, set_scratch_to_belief_, &grid_push_, sizeof(grid_push_));
  DispatchGrid(kMotionTheta, set_belief_to_scratch_, &grid_push_, sizeof(grid_push_));
  if (use_float64_) {
    DispatchReduce(kReduceSum, kReduceNormalize);
    DispatchScaleFromResult(set_scratch_to_belief_);
  }
  if (!SubmitTimed()) return UpdateResult{0.0};
  double total = 0;
  if (use_float64_) {
    total = ReadResult().total;
  } else {
    total = HostSumPartials();
    if (!Note(ScaleOnHostFactor(set_scratch_to_belief_, total))) return UpdateResult{0.0};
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
    DispatchGrid(id, table_sets_[table], &push, sizeof(push));
    first = last;
  }
  DispatchReduce(kReduceMax, kReduceNormalize);
  DispatchGrid(kBeamApply, set_scratch_to_belief_, &grid_push_, sizeof(grid_push_));
  if (use_float64_) {
    DispatchReduce(kReduceSum, kReduceBeams);
    DispatchScaleFromResult(set_belief_in_place_);
  }
  if (!SubmitTimed()) return UpdateResult{0.0};
  const ResultBlock result = ReadResult();
  double total = 0;  // stays 0 where no likelihood was finite: the belief is unchanged
  if (std::isfinite(result.max_value)) {
    if (use_float64_) {
      total = result.total;
    } else {
      total = HostSumPartials();
      if (!Note(ScaleOnHostFactor(set_belief_in_place_, total))) return UpdateResult{0.0};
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
  DispatchGrid(kSum, set_belief_in_place_, &grid_push_, sizeof(grid_push_));
  if (use_float64_) {
    DispatchReduce(kReduceSum, kReduceNormalize);
    DispatchScaleFromResult(set_belief_in_place_);
  }
  if (!SubmitTimed()) return 0.0;
  double total = 0;
  if (use_float64_) {
    total = ReadResult().total;
  } else {
    total = HostSumPartials();
    if (!Note(ScaleOnHostFactor(set_belief_in_place_, total))) return 0.0;
  }
  journal_.AddNormalize();
  AfterJournal();
  return total;
}

double VulkanBackend::Entropy() {
  if (!status_.ok()) return 0.0;
  timings_.clear();
  if (!Note(recorder_.Begin())) return 0.0;
  DispatchGrid(kEntropy, set_belief_in_place_, &grid_push_, sizeof(grid_push_));
  if (use_float64_) DispatchReduce(kReduceSum, kReduceEntropy);
  if (!SubmitTimed()) return 0.0;
  return use_float64_ ? ReadResult().entropy : HostSumPartials();
}

}  // namespace amloc::vulkan
