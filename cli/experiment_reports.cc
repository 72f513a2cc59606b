#include "cli/experiment_reports.h"

#include <cstdio>
#include <optional>

namespace amloc::cli {

void PrintSensingCurves(const SensingExperimentResult& result, int steps, int runs) {
  std::printf("after %d readings, mean over %d runs:\n", steps, runs);
  for (const SensingPolicyCurves& p : result.policies) {
    std::printf("  %-8s entropy %.3f nats  L1 error %.2f m, %.1f deg\n", p.policy.c_str(),
                p.entropy.mean[steps], p.l1_xy_m.mean[steps], p.l1_theta_deg.mean[steps]);
  }
}

void PrintNavigationTallies(const NavigationTallies& tallies) {
  std::printf("%-10s %6s %8s %14s %16s\n", "policy", "runs", "success", "median time s",
              "median distance m");
  for (const auto& [name, p] : tallies.policies) {
    const auto number = [](const std::optional<double>& v) {
      return v ? std::to_string(*v) : std::string("-");
    };
    std::printf("%-10s %6d %8d %14s %16s\n", name.c_str(), p.runs, p.success,
                number(p.TimeMedian()).c_str(), number(p.DistanceMedian()).c_str());
  }
  if (!tallies.paired.empty()) std::printf("paired, from the same starts:\n");
  for (const PairedComparison& c : tallies.paired) {
    std::printf(
        "  %s vs %s: both localized in %d (%s faster in %d, %s in %d, equal in %d), only %s "
        "in %d, only %s in %d",
        c.a.c_str(), c.b.c_str(), c.both, c.a.c_str(), c.a_faster, c.b.c_str(), c.b_faster, c.equal,
        c.a.c_str(), c.only_a, c.b.c_str(), c.only_b);
    if (c.difference_median) {
      std::printf("; time %s - %s median %+.2f s (quartiles %+.2f, %+.2f)", c.a.c_str(),
                  c.b.c_str(), *c.difference_median, *c.difference_q25, *c.difference_q75);
    }
    std::printf("\n");
  }
}

}  // namespace amloc::cli
