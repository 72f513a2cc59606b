// Random start poses for simulated runs.
#ifndef AMLOC_ENGINE_SIM_RANDOM_POSE_H_
#define AMLOC_ENGINE_SIM_RANDOM_POSE_H_

#include "engine/common/pose.h"
#include "engine/common/status.h"
#include "engine/control/clearance_map.h"
#include "engine/sim/sim_random.h"

namespace amloc {

// Returns a random pose (uniform position and heading) where a disc of
// `clearance` metres fits, drawn from `rng`; an error when 100000 draws find none.
Result<Pose2> RandomFreePose(const ClearanceMap& map, double clearance, SimRandom& rng);

}  // namespace amloc

#endif  // AMLOC_ENGINE_SIM_RANDOM_POSE_H_
