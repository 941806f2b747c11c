#include "fahv/transport/batch_codec.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "fahv/transport/messages.hpp"

namespace fahv::transport {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class Batch>
std::vector<std::vector<std::byte>> split(const std::vector<std::byte>& cdr) {
  using Traits = MessageTraits<Batch>;
  using Sample = typename Traits::Sample;
  const std::string type(Traits::topic.dds_type);
  typename Traits::PubSubType batch_type;
  typename MessageTraits<Sample>::PubSubType sample_type;

  SerializedPayload_t in(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(in.data, cdr.data(), cdr.size());
  in.length = static_cast<std::uint32_t>(cdr.size());
  Batch batch;
  if (!batch_type.deserialize(&in, &batch)) {
    throw std::runtime_error("fahv::transport: a " + type + " sample of " +
                             std::to_string(cdr.size()) + " bytes does not deserialize.");
  }
  if (batch.count() > batch.samples().size()) {
    throw std::runtime_error("fahv::transport: a " + type + " sample has count " +
                             std::to_string(batch.count()) + "; expected at most " +
                             std::to_string(batch.samples().size()) + ".");
  }
  std::vector<std::vector<std::byte>> out;
  out.reserve(batch.count());
  SerializedPayload_t one(sample_type.m_typeSize);
  for (std::uint32_t i = 0; i < batch.count(); ++i) {
    one.length = 0;
    one.pos = 0;
    if (!sample_type.serialize(&batch.samples()[i], &one)) {
      throw std::runtime_error("fahv::transport: sample " + std::to_string(i) + " of a " + type +
                               " does not serialize as " +
                               std::string(MessageTraits<Sample>::topic.dds_type) + ".");
    }
    const auto* p = reinterpret_cast<const std::byte*>(one.data);
    out.emplace_back(p, p + one.length);
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::byte>> split_batch(std::string_view batch_dds_type,
                                                const std::vector<std::byte>& cdr) {
  if (batch_dds_type == topic::plant_state_batch.dds_type)
    return split<fahv_msgs::msg::PlantStateBatch>(cdr);
  if (batch_dds_type == topic::reference_batch.dds_type)
    return split<fahv_msgs::msg::ReferenceBatch>(cdr);
  if (batch_dds_type == topic::control_batch.dds_type)
    return split<fahv_msgs::msg::ControlBatch>(cdr);
  throw std::runtime_error("fahv::transport: " + std::string(batch_dds_type) +
                           " is not a fahvsim batch type.");
}

}  // namespace fahv::transport
