#include "engine/app/localize_outputs.h"

#include <cstdio>
#include <utility>

#include "engine/app/belief_files.h"
#include "engine/io/atomic_file.h"
#include "engine/io/belief_picture.h"
#include "engine/io/directory.h"
#include "engine/io/png_image.h"

namespace amloc {

Status PrepareLocalizeOutputs(const LocalizeOutputs& outputs) {
  Status writable = CheckAllWritable({{outputs.poses_csv, "poses_csv"},
                                      {outputs.summary_json, "summary_json"},
                                      {outputs.belief_out, "belief_out"}});
  if (!writable.ok()) return writable;
  if (outputs.png_dir.empty()) return Status();
  return EnsureDirectory(outputs.png_dir, "png_dir");
}

Status LocalizeWriter::Open() {
  if (outputs_.poses_csv.empty()) return Status();
  poses_.open(outputs_.poses_csv);
  if (!poses_) {
    return WithCode(MakeError(outputs_.poses_csv, 0, "", "cannot open for writing"),
                    ErrorCode::kIo);
  }
  poses_ << "step,time,x,y,theta,entropy,error_xy_m,error_theta_deg,mode_mass,readings_used,"
            "sensor\n";
  return Status();
}

Status LocalizeWriter::AddUpdate(const UpdateRow& r) {
  if (!poses_.is_open()) return Status();
  char row[320];
  std::snprintf(row, sizeof(row), "%d,%.6f,%.4f,%.4f,%.5f,%.6f,", r.step, r.time, r.estimate.x,
                r.estimate.y, r.estimate.theta, r.entropy);
  poses_ << row;
  if (r.error.xy_m) {
    std::snprintf(row, sizeof(row), "%.4f,%.3f", *r.error.xy_m, *r.error.theta_deg);
    poses_ << row;
  } else {
    poses_ << ",";
  }
  std::snprintf(row, sizeof(row), ",%.6f,%d,%d\n", r.mode_mass, r.readings_used, r.sensor);
  poses_ << row << std::flush;
  if (!poses_)
    return WithCode(MakeError(outputs_.poses_csv, 0, "", "write failed"), ErrorCode::kIo);
  return Status();
}

bool LocalizeWriter::PictureDue(int step) const {
  return !outputs_.png_dir.empty() &&
         (step <= 5 || (outputs_.png_every > 0 && step % outputs_.png_every == 0));
}

Status LocalizeWriter::WritePicture(int step, const Belief& belief, const GridMap& grid_map,
                                    const std::optional<Pose2>& truth, const Pose2& estimate) {
  BeliefPictureOptions picture;
  picture.truth = truth;
  picture.estimate = estimate;
  Result<RgbImage> image = RenderBeliefPicture(belief, grid_map, picture);
  if (!image.ok()) return image.error();
  char name[64];
  std::snprintf(name, sizeof(name), "/belief_%05d.png", step);
  return WritePng(outputs_.png_dir + name, image.value());
}

Status LocalizeWriter::Finish(const LocalizeSummary& summary, LocalizeFilter& run,
                              const GridMap& grid_map) {
  // A vanished picture folder must not cost the summary: every output is attempted.
  Status first_failure;
  const auto note = [&first_failure](Status status) {
    if (first_failure.ok() && !status.ok()) first_failure = std::move(status);
  };
  if (!outputs_.belief_out.empty()) {
    BeliefMetadata metadata;
    metadata.map_to_world = grid_map.map_to_world;
    metadata.map_file = map_path_;
    metadata.extra = {{"step", summary.steps}, {"log", log_path_}};
    note(SaveRunBelief(outputs_.belief_out, run, metadata));
  }
  if (!outputs_.summary_json.empty()) {
    note(WriteTextFileAtomically(outputs_.summary_json, summary.ToJson().dump(2) + "\n"));
  }
  return first_failure;
}

}  // namespace amloc
