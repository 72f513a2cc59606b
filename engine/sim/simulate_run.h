// Forwarding header: the `amloc simulate` driver is engine/app/simulate_run.h and
// RandomFreePose engine/sim/random_pose.h. Kept only while
// engine/app/sensing_experiment.cc still includes this path.
#ifndef AMLOC_ENGINE_SIM_SIMULATE_RUN_H_
#define AMLOC_ENGINE_SIM_SIMULATE_RUN_H_

#include "engine/sim/random_pose.h"

#endif  // AMLOC_ENGINE_SIM_SIMULATE_RUN_H_
