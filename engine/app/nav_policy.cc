#include "engine/app/nav_policy.h"

#include "engine/common/enum_names.h"

namespace amloc {
namespace {

constexpr EnumName<NavPolicy> kNavPolicyNames[] = {
    {NavPolicy::kActive, "active"}, {NavPolicy::kWander, "wander"}, {NavPolicy::kWall, "wall"}};

}  // namespace

std::string NavPolicyName(NavPolicy policy) { return NameOf(policy, kNavPolicyNames); }

Result<NavPolicy> ParseNavPolicy(const std::string& name, const std::string& field) {
  return ParseName(name, kNavPolicyNames, field);
}

}  // namespace amloc
