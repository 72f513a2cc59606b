// The Vulkan compute backend of the Markov filter: the FilterBackend operations as
// GLSL compute shaders (shaders/), with the belief resident on the device.
//
// What crosses the bus: the range tables and the free mask once at construction;
// per update only the motion plan or the beams' log-likelihood rows go up and the
// few bytes of the reduction results come down. SetBelief uploads; GetBelief
// downloads only when the device's belief changed since the last download.
//
// The belief and the scratch are two grid buffers that swap roles: the motion's
// three passes end in the scratch, which then becomes the belief. The motion leaves
// its renormalisation to the sensor update, which scales each cell in the pass that
// multiplies in the likelihoods (as the CPU backend does); every other reader
// applies the factor first.
//
// Reductions accumulate per workgroup in a fixed order, then in one workgroup
// (double where the device has shaderFloat64, else float partials summed on the
// host in double), so every result repeats bit for bit from run to run.
//
// The expected entropy runs on the device too: the exact method's range histogram
// as 64-bit fixed-point integer sums (exact and order-free; vulkan_entropy.cc) and
// the exhaustive double sum over cells and readings.
//
// Recovery: the host copy of the belief (as of the last upload or download) and a
// journal of the belief-changing operations since then are enough to rebuild the
// belief elsewhere after a device failure (RecoverInto; see fallback_backend.h).
//
// The arithmetic is the ReferenceBackend's (reference_backend.cc) element by
// element; results differ from it only by float rounding (exp/log and summation
// order).
#ifndef AMLOC_ENGINE_VULKAN_VULKAN_BACKEND_H_
#define AMLOC_ENGINE_VULKAN_VULKAN_BACKEND_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/backend/filter_backend.h"
#include "engine/common/status.h"
#include "engine/sensor/range_table.h"
#include "engine/vulkan/buffers.h"
#include "engine/vulkan/commands.h"
#include "engine/vulkan/device.h"
#include "engine/vulkan/op_journal.h"
#include "engine/vulkan/pipelines.h"
#include "engine/vulkan/push_constants.h"

namespace amloc::vulkan {

struct VulkanBackendOptions {
  VulkanDeviceOptions device;
  // Use float partial sums and host double accumulation even where the device has
  // shaderFloat64 (the path of devices without it; for tests).
  bool force_float_partials = false;
  // Time every dispatch with GPU timestamps (see last_timings()).
  bool profile = false;
  std::uint32_t workgroup_size = 256;  // power of two, ≤ the device's limit
  std::uint32_t items_per_thread = 4;
  // Test hook: the Nth device submission after setup fails as a lost device would
  // (0 = never). The scheduler sets it from AMLOC_VULKAN_FAIL_AT.
  std::uint32_t fail_at_submission = 0;
};

class VulkanBackend : public ComputeBackend {
 public:
  // Returns a backend on the best allowed device over `tables.geometry` with
  // `free_mask` ([y][x], row stride, 1 = free); the tables and mask are uploaded.
  // Errors: no usable device, a grid or table larger than the device's storage
  // buffers, out of device memory, a failing driver.
  static Result<std::unique_ptr<VulkanBackend>> Create(std::shared_ptr<const RangeTableSet> tables,
                                                       const AlignedBuffer<std::uint8_t>& free_mask,
                                                       const VulkanBackendOptions& options);
  ~VulkanBackend() override;

  bool Supports(BackendOp op) const override;
  // Returns e.g. "vulkan NVIDIA H100 (f64 reductions)".
  std::string Describe() const override;
  void SetBelief(const Belief& belief) override;
  const Belief& GetBelief() override;
  UpdateResult ApplyMotion(const MotionPlan& plan) override;
  UpdateResult ApplyBeams(const std::vector<BeamLikelihood>& beams) override;
  double Normalize() override;
  double Entropy() override;
  // Σ Bel on the device (no download).
  double TotalMass() override;
  // The most likely cell of the downloaded belief.
  std::size_t ArgMax() override;
  // On the host over the downloaded belief, then uploaded.
  double MixUniform(double epsilon) override;
  // The histograms on the device over its copy of `table` (a table of this
  // backend's set; another table, or too many bins for the device, runs the host
  // loops of host_belief_ops.h). Each A_d is an exact integer sum of Bel·2^k
  // (Σ Bel·2^k ≤ 2^61), short only of the parts of a cell below 2^-k, then
  // rounded once to double.
  std::vector<std::vector<double>> RangeHistograms(const RangeTable& table,
                                                   const std::vector<int>& offsets,
                                                   int num_bins) override;
  // The exhaustive sum on the device: double with shaderFloat64 (logarithms by a
  // double series), else float partials (relative error about 1e-6).
  double ExhaustiveExpectedEntropy(const RangeTable& table, int offset,
                                   const std::vector<double>& likelihood, int num_bins) override;

  // Sets `target`'s belief to this backend's belief as of before its first failed
  // operation (or now, while none failed): the host copy plus a replay of the
  // journal. Costs a replay of at most kMaxJournal operations on `target`.
  void RecoverInto(FilterBackend& target) const;
  // Journal entries after which the belief is downloaded (a new recovery point).
  static constexpr std::size_t kMaxJournal = 16;

  // Returns ok while every device operation succeeded, else the first error (a
  // lost device, say). After an error the operations do nothing and return 0.
  const Status& status() const { return status_; }
  // Returns the device's name.
  std::string device_name() const { return device_->name(); }
  // Returns whether the reductions run in double on the device.
  bool device_float64() const { return use_float64_; }
  // Returns the GPU times of the dispatches of the last operation (profile on).
  const std::vector<DispatchTiming>& last_timings() const { return timings_; }

 private:
  // The pipelines, by purpose.
  enum PipelineId {
    kMotionY,
    kMotionX,
    kMotionTheta,
    kBeamLoglik8,
    kBeamLoglik16,
    kReduceMax,
    kBeamApply,
    kSum,
    kEntropy,
    kReduceSum,
    kScale,
    kRangeHistogram8,
    kRangeHistogram16,
    kHistogramReduce,
    kExhaustive8,
    kExhaustive16,
    kReduceRows,
    kPipelineCount,
  };

  VulkanBackend() = default;
  Status Init(std::shared_ptr<const RangeTableSet> tables,
              const AlignedBuffer<std::uint8_t>& free_mask, const VulkanBackendOptions& options);
  // Copies host bytes into a device buffer through the staging buffer.
  Status Upload(const void* data, VkDeviceSize bytes, const VulkanBuffer& dst);
  // Copies a device buffer into host memory through the staging buffer.
  Status Download(const VulkanBuffer& src, VkDeviceSize bytes, void* data);
  // Makes the params buffer hold at least `words` 32-bit words.
  Status EnsureParams(std::size_t words);
  // Records a pass over the whole grid with `set` and a grid-shaped push block.
  void DispatchGrid(PipelineId id, VkDescriptorSet set, const void* push, std::uint32_t bytes);
  // Records a single-workgroup final reduction.
  void DispatchReduce(PipelineId id, ReduceMode mode);
  // Records the scaling pass src → dst by the factor of the result buffer.
  void DispatchScaleFromResult(VkDescriptorSet set);
  // Records the scaling of the belief by a motion's pending renormalisation, if any.
  void RecordPendingScale();
  // Applies a motion's pending renormalisation in a submission of its own.
  Status FlushPendingScale();
  // Returns Σ of the float partials, in order, in double (the non-f64 path).
  double HostSumPartials() const;
  // Scales the belief in place by 1 / `total` in a submission of its own.
  Status ScaleOnHostFactor(double total);
  // Submits what was recorded and waits (with the fault-injection hook).
  Status Submit();
  // Submits an operation's passes and keeps their timings; false (noted) on failure.
  bool SubmitTimed();
  // Returns the index of `table` in this backend's set, or -1.
  int TableIndex(const RangeTable& table) const;
  // Returns Σ Bel from the device (sum pass, then the reduction or the host sum).
  Result<double> DeviceTotal();
  // The histograms of one batch of offsets (fits the scratch buffer), appended.
  Status HistogramBatch(int table, const std::vector<int>& offsets, int num_bins, double total,
                        std::vector<std::vector<double>>& out);
  // After a journal entry: a download (a new recovery point) when the journal is
  // full; if that fails, the entry is dropped, so the operation counts as failed.
  void AfterJournal();
  // Returns the result block as the last reduction left it.
  ResultBlock ReadResult() const;
  // Records `status` as the backend's first error; returns whether it was ok.
  bool Note(const Status& status);

  std::shared_ptr<VulkanDevice> device_;
  std::shared_ptr<const RangeTableSet> tables_;
  GridGeometry geometry_;
  VulkanBackendOptions options_;
  bool use_float64_ = false;
  GridPush grid_push_;
  std::uint32_t partial_count_ = 0;

  // The descriptor sets of one assignment of the two grid buffers to belief and
  // scratch: (src, dst, bytes) = (belief, scratch, mask), (scratch, belief, mask),
  // (belief, belief, mask), and (belief, scratch, table t) per table.
  struct GridSets {
    VkDescriptorSet belief_to_scratch = VK_NULL_HANDLE;
    VkDescriptorSet scratch_to_belief = VK_NULL_HANDLE;
    VkDescriptorSet belief_in_place = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> tables;
  };

  // Returns the grid buffer that holds the belief.
  const VulkanBuffer& belief_buffer() const { return grid_buffers_[belief_at_]; }
  // Returns the other grid buffer (motion: intermediate passes; sensor: log-likelihoods).
  const VulkanBuffer& scratch_buffer() const { return grid_buffers_[1 - belief_at_]; }
  // Returns the descriptor sets of the current assignment.
  const GridSets& sets() const { return sets_[belief_at_]; }
  // Binds (or, with `allocate`, allocates) both assignments' descriptor sets.
  Status BindSets(bool allocate);

  // Device buffers (declared after device_, so destroyed before it).
  VulkanBuffer grid_buffers_[2];
  int belief_at_ = 0;  // which grid buffer holds the belief
  VulkanBuffer mask_buffer_;
  AlignedBuffer<std::uint8_t> host_free_mask_;  // for MixUniform on the host
  std::vector<VulkanBuffer> table_buffers_;
  VulkanBuffer partials_buffer_;
  VulkanBuffer maxima_buffer_;
  VulkanBuffer params_buffer_;   // host-visible
  VulkanBuffer result_buffer_;   // host-visible
  VulkanBuffer staging_buffer_;  // host-visible

  PipelineLayout layout_;
  std::vector<ComputePipeline> pipelines_;
  CommandRecorder recorder_;
  GridSets sets_[2];  // by belief_at_
  // The factor the last motion left for the next reader of the belief (1: none).
  float pending_scale_ = 1.0f;

  Belief host_belief_;  // the recovery point: the belief at the last sync
  Belief download_;     // chunked downloads land here first (allocated when needed)
  bool host_valid_ = false;
  OpJournal journal_;
  bool histogram_pipelines_ = false;  // the histogram fits the device's shared memory
  bool setup_done_ = false;
  std::uint32_t submissions_ = 0;  // since setup
  Status status_;
  std::vector<DispatchTiming> timings_;
};

}  // namespace amloc::vulkan

#endif  // AMLOC_ENGINE_VULKAN_VULKAN_BACKEND_H_
