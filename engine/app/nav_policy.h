// Who moves the robot in a navigation run: active navigation, or one of the
// simulator's passive controllers.
#ifndef AMLOC_ENGINE_APP_NAV_POLICY_H_
#define AMLOC_ENGINE_APP_NAV_POLICY_H_

#include <string>

#include "engine/common/enum_names.h"
#include "engine/common/status.h"

namespace amloc {

enum class NavPolicy { kActive, kWander, kWall };

// The names of each NavPolicy, as options and outputs spell them.
inline constexpr EnumName<NavPolicy> kNavPolicyNames[] = {
    {NavPolicy::kActive, "active"}, {NavPolicy::kWander, "wander"}, {NavPolicy::kWall, "wall"}};

// Returns "active", "wander" or "wall".
std::string NavPolicyName(NavPolicy policy);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAV_POLICY_H_
