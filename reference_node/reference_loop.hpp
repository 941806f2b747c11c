// The reference node's loop over DDS (the step protocol: fahv/lockstep/node_common.hpp).
#pragma once

#include "fahv/lockstep/node_common.hpp"

namespace fahv::reference_node {

/// Runs to the end of the flight; throws lockstep::LockstepError otherwise.
void run_reference_node(const lockstep::NodeCommon& common);

}  // namespace fahv::reference_node
