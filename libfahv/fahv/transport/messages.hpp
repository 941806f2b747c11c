#pragma once
// The generated fahvsim message types and, per type, its PubSubType and topic.
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <vector>

#include "builtin_interfaces/msg/Time.h"
#include "builtin_interfaces/msg/TimePubSubTypes.h"
#include "fahv/transport/topics.hpp"
#include "fahv_msgs/msg/Control.h"
#include "fahv_msgs/msg/ControlBatch.h"
#include "fahv_msgs/msg/ControlBatchPubSubTypes.h"
#include "fahv_msgs/msg/ControlPubSubTypes.h"
#include "fahv_msgs/msg/PlantState.h"
#include "fahv_msgs/msg/PlantStateBatch.h"
#include "fahv_msgs/msg/PlantStateBatchPubSubTypes.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"
#include "fahv_msgs/msg/Reference.h"
#include "fahv_msgs/msg/ReferenceBatch.h"
#include "fahv_msgs/msg/ReferenceBatchPubSubTypes.h"
#include "fahv_msgs/msg/ReferencePubSubTypes.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"

namespace fahv::transport {

// MessageTraits<T>::PubSubType, ::topic (the fahvsim topic carrying T).
template <class T>
struct MessageTraits;

template <>
struct MessageTraits<fahv_msgs::msg::PlantState> {
  using PubSubType = fahv_msgs::msg::PlantStatePubSubType;
  static constexpr TopicInfo topic = topic::plant_state;
};
template <>
struct MessageTraits<fahv_msgs::msg::Reference> {
  using PubSubType = fahv_msgs::msg::ReferencePubSubType;
  static constexpr TopicInfo topic = topic::reference;
};
template <>
struct MessageTraits<fahv_msgs::msg::Control> {
  using PubSubType = fahv_msgs::msg::ControlPubSubType;
  static constexpr TopicInfo topic = topic::control;
};
template <>
struct MessageTraits<rosgraph_msgs::msg::Clock> {
  using PubSubType = rosgraph_msgs::msg::ClockPubSubType;
  static constexpr TopicInfo topic = topic::clock;
};

template <>
struct MessageTraits<fahv_msgs::msg::PlantStateBatch> {
  using PubSubType = fahv_msgs::msg::PlantStateBatchPubSubType;
  using Sample = fahv_msgs::msg::PlantState;
  static constexpr TopicInfo topic = topic::plant_state_batch;
};
template <>
struct MessageTraits<fahv_msgs::msg::ReferenceBatch> {
  using PubSubType = fahv_msgs::msg::ReferenceBatchPubSubType;
  using Sample = fahv_msgs::msg::Reference;
  static constexpr TopicInfo topic = topic::reference_batch;
};
template <>
struct MessageTraits<fahv_msgs::msg::ControlBatch> {
  using PubSubType = fahv_msgs::msg::ControlBatchPubSubType;
  using Sample = fahv_msgs::msg::Control;
  static constexpr TopicInfo topic = topic::control_batch;
};

// One TypeSupport per fahvsim message type (for registration and size look-ups).
inline std::vector<eprosima::fastdds::dds::TypeSupport> fahvsim_type_supports() {
  using eprosima::fastdds::dds::TypeSupport;
  return {
      TypeSupport(new builtin_interfaces::msg::TimePubSubType()),
      TypeSupport(new rosgraph_msgs::msg::ClockPubSubType()),
      TypeSupport(new fahv_msgs::msg::PlantStatePubSubType()),
      TypeSupport(new fahv_msgs::msg::ReferencePubSubType()),
      TypeSupport(new fahv_msgs::msg::ControlPubSubType()),
      TypeSupport(new fahv_msgs::msg::PlantStateBatchPubSubType()),
      TypeSupport(new fahv_msgs::msg::ReferenceBatchPubSubType()),
      TypeSupport(new fahv_msgs::msg::ControlBatchPubSubType()),
  };
}

}  // namespace fahv::transport
