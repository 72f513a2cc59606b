// Who moves the robot in a navigation run: active navigation, or one of the
// simulator's passive controllers.
#ifndef AMLOC_ENGINE_APP_NAV_POLICY_H_
#define AMLOC_ENGINE_APP_NAV_POLICY_H_

#include <string>

#include "engine/common/status.h"

namespace amloc {

enum class NavPolicy { kActive, kWander, kWall };

// Returns "active", "wander" or "wall".
std::string NavPolicyName(NavPolicy policy);
// Returns the policy of that name, or an error naming `field`.
Result<NavPolicy> ParseNavPolicy(const std::string& name, const std::string& field);

}  // namespace amloc

#endif  // AMLOC_ENGINE_APP_NAV_POLICY_H_
