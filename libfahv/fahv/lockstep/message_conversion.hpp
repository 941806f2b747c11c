// The loop's samples (fahv/loop/samples.hpp) to and from their DDS messages:
// field by field copies, so a distributed run computes on the same bits as an
// in-process one.
#pragma once

#include "fahv/loop/samples.hpp"
#include "fahv/transport/messages.hpp"

namespace fahv::lockstep {

fahv_msgs::msg::PlantState to_message(const loop::StateSample& s);
loop::StateSample from_message(const fahv_msgs::msg::PlantState& m);

fahv_msgs::msg::Reference to_message(const loop::ReferenceSample& s);
loop::ReferenceSample from_message(const fahv_msgs::msg::Reference& m);

fahv_msgs::msg::Control to_message(const loop::ControlSample& s);
loop::ControlSample from_message(const fahv_msgs::msg::Control& m);

rosgraph_msgs::msg::Clock clock_message(double t_s);

}  // namespace fahv::lockstep
