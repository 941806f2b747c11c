#pragma once
// Which reader of one KEEP_LAST writer missed how many samples.
//
// The writer keeps its last `depth` samples (qos.hpp, observable lane): when
// sample n is written, n - depth leaves its history, and a reader that had
// not received it by then never gets it (Fast DDS tells it with a GAP or a
// heartbeat whose first sequence number is past it, and the reader's next
// ACKNACK acknowledges past it). So a sample counts as missed by a reader when
// that reader's acknowledgment of it arrives only after the sample left the
// history (on_ack, called for every ACKNACK: ack_ledger.hpp), or, at the
// writer's end, when that reader, still matched, never acknowledged it.
// A reader is owed the samples written after it matched (or its first
// ACKNACK, if that came first; volatile: nothing written before). Sequence numbers are the writer's
// own: 1, 2, ... (one per sample written).
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "fahv/transport/rtps_acknack.hpp"

namespace fahv::transport {

/// A reader's GUID: participant prefix (12 bytes) and entity id (4 bytes).
using ReaderGuid = std::array<std::uint8_t, 16>;

struct ReaderLoss {
  ReaderGuid reader{};
  std::int64_t first = 0;   ///< first sequence number owed to it
  std::int64_t owed = 0;    ///< samples written since then
  std::int64_t missed = 0;  ///< of those, never received
  bool matched = true;      ///< still matched at the report
};

class ReaderLosses {
 public:
  /// `reader` matched when `written` samples were written: owed what follows.
  void on_match(const ReaderGuid& reader, std::int64_t written);
  /// `reader` unmatched (it left, or its participant's lease expired): what
  /// had left the history unacknowledged by then is missed; nothing after.
  void on_unmatch(const ReaderGuid& reader, std::int64_t written, std::int64_t depth);
  /// An ACKNACK of `reader`: every sequence number below `base` acknowledged,
  /// when `written` samples were written by a writer with history `depth`.
  void on_ack(const ReaderGuid& reader, std::int64_t base, std::int64_t written,
              std::int64_t depth);
  /// Every reader that acknowledged something, with `matched` the readers
  /// matched now; `at_end`: what a matched reader has not acknowledged of
  /// the `written` samples is missed too (call after the last flush).
  /// A matched reader has also missed what left the history (written -
  /// depth) before it acknowledged it, acknowledgment or not (a stopped reader
  /// sends none).
  std::vector<ReaderLoss> losses(std::int64_t written, std::int64_t depth,
                                 const std::vector<ReaderGuid>& matched, bool at_end) const;

 private:
  struct Entry {
    std::int64_t first_written = 0;  // samples written at its first ACKNACK
    std::int64_t base = 0;           // every sequence number below it acknowledged
    std::int64_t missed = 0;         // acknowledged only after they left the history
    std::int64_t gone_at = -1;       // samples written when it unmatched (-1: matched)
  };
  std::map<ReaderGuid, Entry> entries_;
};

}  // namespace fahv::transport
