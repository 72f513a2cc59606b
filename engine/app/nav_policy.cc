#include "engine/app/nav_policy.h"

namespace amloc {

std::string NavPolicyName(NavPolicy policy) { return NameOf(policy, kNavPolicyNames); }

}  // namespace amloc
