#include "engine/app/localize_outputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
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
                                      {outputs.belief_out, "belief_out"},
                                      {outputs.checkpoint, "checkpoint"}});
  if (!writable.ok()) return writable;
  if (outputs.png_dir.empty()) return Status();
  return EnsureDirectory(outputs.png_dir, "png_dir");
}

Status LocalizeWriter::Open(std::optional<std::uint64_t> resume_bytes) {
  if (outputs_.poses_csv.empty()) return Status();
  if (resume_bytes) {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(outputs_.poses_csv, error);
    if (error || size < *resume_bytes) {
      return MakeError(outputs_.poses_csv, 0, "poses_csv",
                       "holds fewer rows than the checkpoint's " + std::to_string(*resume_bytes) +
                           " bytes; resume needs the run's own");
    }
    std::filesystem::resize_file(outputs_.poses_csv, *resume_bytes, error);
    poses_.open(outputs_.poses_csv, std::ios::app);
    poses_bytes_ = *resume_bytes;
    if (error || !poses_) {
      return WithCode(MakeError(outputs_.poses_csv, 0, "", "cannot open for appending"),
                      ErrorCode::kIo);
    }
    return Status();
  }
  poses_.open(outputs_.poses_csv);
  if (!poses_) {
    return WithCode(MakeError(outputs_.poses_csv, 0, "", "cannot open for writing"),
                    ErrorCode::kIo);
  }
  const std::string header =
      "step,time_s,x_m,y_m,theta_rad,entropy,error_xy_m,error_theta_deg,mode_mass,readings_used,"
      "sensor\n";
  poses_ << header;
  poses_bytes_ = header.size();
  return Status();
}

Status LocalizeWriter::AddUpdate(const UpdateRow& r) {
  if (!poses_.is_open()) return Status();
  char field[320];
  std::snprintf(field, sizeof(field), "%d,%.6f,%.4f,%.4f,%.5f,%.6f,", r.step, r.time, r.estimate.x,
                r.estimate.y, r.estimate.theta, r.entropy);
  std::string row = field;
  if (r.error.xy_m) {
    std::snprintf(field, sizeof(field), "%.4f,%.3f", *r.error.xy_m, *r.error.theta_deg);
    row += field;
  } else {
    row += ",";
  }
  std::snprintf(field, sizeof(field), ",%.6f,%d,%d\n", r.mode_mass, r.readings_used, r.sensor);
  row += field;
  poses_ << row << std::flush;
  poses_bytes_ += row.size();
  if (!poses_)
    return WithCode(MakeError(outputs_.poses_csv, 0, "", "write failed"), ErrorCode::kIo);
  return Status();
}

bool LocalizeWriter::PictureDue(int step) const {
  const std::vector<int>& strip = outputs_.strip;
  return !outputs_.png_dir.empty() &&
         (step <= 5 || (outputs_.png_every > 0 && step % outputs_.png_every == 0) ||
          std::find(strip.begin(), strip.end(), step) != strip.end());
}

Status LocalizeWriter::WritePicture(int step, const Belief& belief, const GridMap& grid_map,
                                    const std::optional<Pose2>& truth, const Pose2& estimate,
                                    const std::string& caption) {
  BeliefPictureOptions picture;
  picture.truth = truth;
  picture.estimate = estimate;
  picture.caption = caption;
  picture.reduction = outputs_.picture_theta;
  Result<Figure> figure = RenderBeliefPicture(belief, grid_map, picture);
  if (!figure.ok()) return figure.error();
  char stem[64];
  std::snprintf(stem, sizeof(stem), "/belief_%05d", step);
  KeepForStrip(step, figure.value());
  return figure.value().Write(FigureFileName(outputs_.png_dir + stem, outputs_.figure_format),
                              outputs_.figure_format);
}

void LocalizeWriter::KeepForStrip(int step, const Figure& figure) {
  const std::vector<int>& strip = outputs_.strip;
  if (std::find(strip.begin(), strip.end(), step) != strip.end())
    strip_figures_.insert_or_assign(step, figure);
  if (std::find(strip.begin(), strip.end(), 0) != strip.end())
    strip_figures_.insert_or_assign(0, figure);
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
  if (!outputs_.strip.empty()) {
    // Updates the run never reached (a short log, or before a resume) are left out.
    std::vector<Figure> shown;
    for (int step : outputs_.strip) {
      const auto kept = strip_figures_.find(step);
      if (kept != strip_figures_.end()) shown.push_back(kept->second);
    }
    if (!shown.empty()) {
      note(ComposeStrip(shown).Write(
          FigureFileName(outputs_.png_dir + "/strip", outputs_.figure_format),
          outputs_.figure_format));
    }
  }
  return first_failure;
}

}  // namespace amloc
