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

void PrintPolicyTable(const std::map<std::string, PolicyTally>& policies) {
  std::printf("%-8s %6s %8s %14s %16s\n", "policy", "runs", "success", "median time s",
              "median distance m");
  for (const auto& [name, p] : policies) {
    const auto number = [](const std::optional<double>& v) {
      return v ? std::to_string(*v) : std::string("-");
    };
    std::printf("%-8s %6d %8d %14s %16s\n", name.c_str(), p.runs, p.success,
                number(p.TimeMedian()).c_str(), number(p.DistanceMedian()).c_str());
  }
}

}  // namespace amloc::cli
