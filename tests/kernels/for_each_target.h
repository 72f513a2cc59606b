// Runs a test body once per SIMD target compiled into the binary and supported by
// this CPU, with Highway's dispatch forced to that target.
#ifndef AMLOC_TESTS_KERNELS_FOR_EACH_TARGET_H_
#define AMLOC_TESTS_KERNELS_FOR_EACH_TARGET_H_

#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "hwy/highway.h"
#include "kernels/belief_kernels.h"

namespace amloc::kernels {

// Restores normal dispatch when it goes out of scope, also when a REQUIRE throws.
struct DispatchReset {
  ~DispatchReset() { hwy::SetSupportedTargetsForTest(0); }
};

// Calls body() once per compiled and supported target, with dispatch forced to it.
template <class Body>
void ForEachTarget(Body&& body) {
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  REQUIRE_FALSE(targets.empty());
  DispatchReset reset;
  for (const std::int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    const std::string name = hwy::TargetName(target);
    INFO("SIMD target " << name);
    REQUIRE(std::string(ActiveTargetName()) == name);
    body();
  }
}

}  // namespace amloc::kernels

#endif  // AMLOC_TESTS_KERNELS_FOR_EACH_TARGET_H_
