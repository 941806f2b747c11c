// The controller node's loop over DDS (the step protocol: fahv/lockstep/node_common.hpp).
#pragma once

#include "fahv/lockstep/node_common.hpp"

namespace fahv::controller_node {

/// Runs to the end of the flight; throws lockstep::LockstepError otherwise.
void run_controller_node(const lockstep::NodeCommon& common);

}  // namespace fahv::controller_node
