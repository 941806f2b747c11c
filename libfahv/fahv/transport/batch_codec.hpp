#pragma once
// Batch messages (fahv_msgs/msg/PlantStateBatch, ReferenceBatch, ControlBatch) as the recorder
// needs them: the serialized CDR of each sample of a batch, byte for byte what
// a writer of the per-step topic sends for that sample.
#include <cstddef>
#include <string_view>
#include <vector>

namespace fahv::transport {

/// `cdr` is one serialized batch (encapsulation header included) of DDS type
/// `batch_dds_type` (topic::batch_feeds: "fahv_msgs::msg::dds_::PlantStateBatch_",
/// "...ReferenceBatch_", "...ControlBatch_"). Returns samples[0 .. count-1], each
/// serialized on its own. Throws std::runtime_error naming the type for an
/// unknown type, a payload that does not deserialize, or count > 64.
std::vector<std::vector<std::byte>> split_batch(std::string_view batch_dds_type,
                                                const std::vector<std::byte>& cdr);

}  // namespace fahv::transport
