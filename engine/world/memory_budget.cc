#include "engine/world/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace amloc {
std::string Gib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f GiB", bytes / 1073741824.0);
  return text;
}

std::uint64_t FilterMemoryBytes(const GridGeometry& geometry, int tables, int bytes_per_bin) {
  const std::uint64_t cells = geometry.padded_size();
  return cells * (2 * sizeof(float) + static_cast<std::uint64_t>(tables) * bytes_per_bin);
}

std::uint64_t DefaultMemoryLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 4ull << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

Status CheckMemory(const GridGeometry& geometry, std::uint64_t needed, std::uint64_t limit) {
  if (needed <= limit) return Status();
  const double ratio = static_cast<double>(needed) / limit;
  // Memory scales with 1/res² and with the angle count.
  const double coarser_res = geometry.xy_res() * std::sqrt(ratio) * 1.05;
  const int fewer_angles = static_cast<int>(std::floor(geometry.ntheta() / ratio));
  char advice[160];
  std::snprintf(advice, sizeof(advice), "{xy_res} %.3g", coarser_res);
  std::string message = "grid " + std::to_string(geometry.nx()) + " x " +
                        std::to_string(geometry.ny()) + " x " + std::to_string(geometry.ntheta()) +
                        " needs " + Gib(needed) + ", over the limit of " + Gib(limit) +
                        " ({memory_limit_gb}); " + advice;
  if (fewer_angles >= 4) message += " or {angles} " + std::to_string(fewer_angles);
  message += " would fit";
  return WithCode(MakeError("", 0, "grid", message), ErrorCode::kRefusedMemory);
}

std::uint64_t PeakResidentBytes() {
  struct rusage usage {};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

void ResetPeakResident() {
  if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

std::uint64_t PeakResidentSinceReset() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

}  // namespace amloc
