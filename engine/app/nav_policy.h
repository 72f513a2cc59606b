// Who moves the robot in a navigation run: active navigation (the paper's
// greedy eq. 9, or the information rate: engine/nav/active_navigator.h), or one
// of the simulator's passive controllers.
#ifndef AMLOC_ENGINE_APP_NAV_POLICY_H_
#define AMLOC_ENGINE_APP_NAV_POLICY_H_

#include <string>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"

namespace amloc {

enum class NavPolicy { kActive, kLookahead, kWander, kWall };

// The names of each NavPolicy, as options and outputs spell them.
inline constexpr EnumName<NavPolicy> kNavPolicyNames[] = {{NavPolicy::kActive, "active"},
                                                          {NavPolicy::kLookahead, "lookahead"},
                                                          {NavPolicy::kWander, "wander"},
                                                          {NavPolicy::kWall, "wall"}};

// Returns "active", "lookahead", "wander" or "wall".
std::string NavPolicyName(NavPolicy policy);

// Returns whether `policy` decides targets (active, lookahead) rather than wandering.
inline bool DecidesTargets(NavPolicy policy) {
  return policy == NavPolicy::kActive || policy == NavPolicy::kLookahead;
}

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAV_POLICY_H_
