#include "engine/eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace amloc {

std::optional<double> LogLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  std::set<double> distinct;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && x[i] > 0 && y[i] > 0) {
      lx.push_back(std::log(x[i]));
      ly.push_back(std::log(y[i]));
      distinct.insert(x[i]);
    }
  }
  if (distinct.size() < 2) return std::nullopt;
  const double n = static_cast<double>(lx.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
  mx /= n;
  my /= n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxy += (lx[i] - mx) * (ly[i] - my);
    sxx += (lx[i] - mx) * (lx[i] - mx);
  }
  return sxy / sxx;
}

MeanCurve MeanOverRuns(const std::vector<std::vector<double>>& runs, int length) {
  MeanCurve curve;
  curve.mean.assign(length, std::nan(""));
  curve.stddev.assign(length, std::nan(""));
  curve.count.assign(length, 0);
  for (int i = 0; i < length; ++i) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (const auto& run : runs) {
      if (i < static_cast<int>(run.size()) && std::isfinite(run[i])) {
        sum += run[i];
        sum2 += run[i] * run[i];
        ++n;
      }
    }
    curve.count[i] = n;
    if (n == 0) continue;
    curve.mean[i] = sum / n;
    curve.stddev[i] = std::sqrt(std::max(0.0, sum2 / n - curve.mean[i] * curve.mean[i]));
  }
  return curve;
}

}  // namespace amloc
