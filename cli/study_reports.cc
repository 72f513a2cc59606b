#include "cli/study_reports.h"

#include <cmath>

namespace amloc::cli {

void PrintResolutionTable(const ResolutionStudyResult& result) {
  std::printf("%6s %6s %12s %9s %9s %9s %8s %8s %8s %8s %8s\n", "xy_res", "angles", "cells",
              "mem_MB", "rss_MB", "ms/upd", "fix", "within", "median", "1-mode", "after");
  for (const ResolutionRow& g : result.rows) {
    std::printf("%6.3g %6d %12.0f %9.1f ", g.xy_res, g.angles, g.cells, g.memory_mb);
    if (g.refused) {
      std::printf("refused: %s\n", g.note.c_str());
      continue;
    }
    PrintOptional("%9.1f ", g.peak_rss_mb);
    PrintOptional("%9.2f ", g.per_update_ms());
    PrintOptional("%8.0f ", g.metrics.first_within_step);
    PrintOptional("%8.3f ", g.metrics.fraction_within_after_first);
    PrintOptional("%8.3f ", g.metrics.median_error_xy_m);
    PrintOptional("%8.0f ", g.mode.first_collapsed_step);
    PrintOptional("%8.3f", g.mode.fraction_collapsed_after_first);
    std::printf("\n");
  }
  const ResolutionFits& fits = result.fits;
  std::printf("log-log slope of time per update against cells: ");
  PrintOptional("%.2f", fits.per_update_ms);
  std::printf(" (updates 2-6: ");
  PrintOptional("%.2f", fits.first_updates_ms);
  std::printf(
      ")\n(fix: first update within tolerance; within: share of updates within after it;\n"
      " median: median error in m; 1-mode: first update with >= 0.9 of the mass in one\n"
      " mode; after: share of updates in one mode after it)\n");
}

void PrintKidnapRuns(const KidnapStudyResult& result) {
  for (const KidnapRun& run : result.runs) {
    std::printf("recovery %-5g: error before the kidnap %.2f m, ", run.recovery,
                run.error_before_m.value_or(std::nan("")));
    if (run.back_step) {
      std::printf("back within %.1f m from update %d (%d updates after it)", result.tolerance_xy_m,
                  *run.back_step, *run.back_step - result.splice_step);
    } else {
      std::printf("not back within %.1f m by the end", result.tolerance_xy_m);
    }
    std::printf(", final error %.2f m, %.1f s (%.1f ms per update, %s belief)\n",
                run.final_error_m.value_or(std::nan("")), run.total_s, run.per_update_ms,
                run.representation.c_str());
  }
}

}  // namespace amloc::cli
