#pragma once
// What each remote reader has received of this participant's tracked
// writers, from the ACKNACKs it sent (rtps_acknack.hpp, read by
// ack_transport.hpp on the transport's receive threads). Fast DDS 2.9 keeps
// acknowledgments per reader inside its writer but offers no call to read
// them; the observable lane needs them to say which observer missed which
// samples (reader_losses.hpp).
#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <vector>

#include "fahv/transport/reader_losses.hpp"
#include "fahv/transport/rtps_acknack.hpp"

namespace fahv::transport {

class AckLedger {
 public:
  /// Count the readers' losses of the writer with this entity id; `written`
  /// (the writer's count of samples written) must outlive untrack().
  void track(std::array<std::uint8_t, 4> writer_entity, const std::atomic<std::int64_t>* written,
             std::int64_t depth);
  void untrack(std::array<std::uint8_t, 4> writer_entity);
  /// From the transport's receive threads.
  void record(const AckNack& ack);
  /// From the writer's listener: a reader matched.
  void on_match(std::array<std::uint8_t, 4> writer_entity, const ReaderGuid& reader);
  void on_unmatch(std::array<std::uint8_t, 4> writer_entity, const ReaderGuid& reader);
  /// The losses of the writer's readers (ReaderLosses::losses).
  std::vector<ReaderLoss> losses(std::array<std::uint8_t, 4> writer_entity,
                                 const std::vector<ReaderGuid>& matched, bool at_end) const;

 private:
  struct Tracked {
    const std::atomic<std::int64_t>* written = nullptr;
    std::int64_t depth = 0;
    ReaderLosses losses;
  };
  mutable std::mutex mutex_;
  std::map<std::array<std::uint8_t, 4>, Tracked> writers_;
};

}  // namespace fahv::transport
