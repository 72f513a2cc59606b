#include "engine/app/nav_policy.h"

namespace amloc {

std::string NavPolicyName(NavPolicy policy) {
  switch (policy) {
    case NavPolicy::kActive:
      return "active";
    case NavPolicy::kWander:
      return "wander";
    case NavPolicy::kWall:
      return "wall";
  }
  return "?";
}

Result<NavPolicy> ParseNavPolicy(const std::string& name, const std::string& field) {
  if (name == "active") return NavPolicy::kActive;
  if (name == "wander") return NavPolicy::kWander;
  if (name == "wall") return NavPolicy::kWall;
  return MakeError("", 0, field, "expected active, wander or wall, got '" + name + "'");
}

}  // namespace amloc
