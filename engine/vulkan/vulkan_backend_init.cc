// The Vulkan backend's setup: the device, its buffers (belief, scratch, tables,
// masks, staging), descriptor sets and compute pipelines (vulkan_backend.h).
#include <algorithm>

#include "engine/vulkan/vk_status.h"
#include "engine/vulkan/vulkan_backend.h"

namespace amloc::vulkan {
namespace {

// Largest staging buffer (bytes); bigger transfers go in chunks.
constexpr VkDeviceSize kMaxStagingBytes = 64ull << 20;
// Dispatches a submission can time.
constexpr std::uint32_t kMaxTimedDispatches = 256;

VkDeviceSize RoundUp4(VkDeviceSize bytes) { return (bytes + 3) / 4 * 4; }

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
  for (VulkanBuffer& grid : grid_buffers_) {
    AMLOC_RETURN_IF_ERROR(make(&grid, grid_bytes, MemoryKind::kDeviceLocal));
  }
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
      device_->handle(), 2 * (3 + static_cast<std::uint32_t>(table_buffers_.size())));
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

  AMLOC_RETURN_IF_ERROR(BindSets(/*allocate=*/true));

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
  AMLOC_RETURN_IF_ERROR(Upload(host_belief_.data(), grid_bytes, belief_buffer()));
  host_valid_ = true;
  setup_done_ = true;  // the fault-injection hook counts from here
  return Status();
}

Status VulkanBackend::BindSets(bool allocate) {
  auto bind = [&](VkDescriptorSet& set, const VulkanBuffer& src, const VulkanBuffer& dst,
                  const VulkanBuffer& bytes) -> Status {
    const BindingBuffers buffers{src.handle(),
                                 dst.handle(),
                                 bytes.handle(),
                                 params_buffer_.handle(),
                                 partials_buffer_.handle(),
                                 maxima_buffer_.handle(),
                                 result_buffer_.handle()};
    if (!allocate) {
      layout_.WriteSet(set, buffers);
      return Status();
    }
    Result<VkDescriptorSet> made = layout_.AllocateSet(buffers);
    if (!made.ok()) return made.error();
    set = made.value();
    return Status();
  };
  for (int at = 0; at < 2; ++at) {
    const VulkanBuffer& bel = grid_buffers_[at];
    const VulkanBuffer& scr = grid_buffers_[1 - at];
    GridSets& sets = sets_[at];
    AMLOC_RETURN_IF_ERROR(bind(sets.belief_to_scratch, bel, scr, mask_buffer_));
    AMLOC_RETURN_IF_ERROR(bind(sets.scratch_to_belief, scr, bel, mask_buffer_));
    AMLOC_RETURN_IF_ERROR(bind(sets.belief_in_place, bel, bel, mask_buffer_));
    sets.tables.resize(table_buffers_.size());
    for (std::size_t t = 0; t < table_buffers_.size(); ++t) {
      AMLOC_RETURN_IF_ERROR(bind(sets.tables[t], bel, scr, table_buffers_[t]));
    }
  }
  return Status();
}

}  // namespace amloc::vulkan
