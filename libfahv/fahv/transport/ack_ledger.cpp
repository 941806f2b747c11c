#include "fahv/transport/ack_ledger.hpp"

#include <algorithm>

namespace fahv::transport {

void AckLedger::track(std::array<std::uint8_t, 4> writer_entity,
                      const std::atomic<std::int64_t>* written, std::int64_t depth) {
  const std::lock_guard lock(mutex_);
  Tracked& t = writers_[writer_entity];
  t.written = written;
  t.depth = depth;
}

void AckLedger::untrack(std::array<std::uint8_t, 4> writer_entity) {
  const std::lock_guard lock(mutex_);
  writers_.erase(writer_entity);
}

void AckLedger::record(const AckNack& ack) {
  const std::lock_guard lock(mutex_);
  const auto w = writers_.find(ack.writer_entity);
  if (w == writers_.end()) return;
  ReaderGuid reader{};
  std::copy(ack.reader_prefix.begin(), ack.reader_prefix.end(), reader.begin());
  std::copy(ack.reader_entity.begin(), ack.reader_entity.end(), reader.begin() + 12);
  w->second.losses.on_ack(reader, ack.base, w->second.written->load(std::memory_order_acquire),
                          w->second.depth);
}

void AckLedger::on_match(std::array<std::uint8_t, 4> writer_entity, const ReaderGuid& reader) {
  const std::lock_guard lock(mutex_);
  const auto w = writers_.find(writer_entity);
  if (w == writers_.end()) return;
  w->second.losses.on_match(reader, w->second.written->load(std::memory_order_acquire));
}

void AckLedger::on_unmatch(std::array<std::uint8_t, 4> writer_entity, const ReaderGuid& reader) {
  const std::lock_guard lock(mutex_);
  const auto w = writers_.find(writer_entity);
  if (w == writers_.end()) return;
  w->second.losses.on_unmatch(reader, w->second.written->load(std::memory_order_acquire),
                              w->second.depth);
}

std::vector<ReaderLoss> AckLedger::losses(std::array<std::uint8_t, 4> writer_entity,
                                          const std::vector<ReaderGuid>& matched,
                                          bool at_end) const {
  const std::lock_guard lock(mutex_);
  const auto w = writers_.find(writer_entity);
  if (w == writers_.end()) return {};
  return w->second.losses.losses(w->second.written->load(std::memory_order_acquire),
                                 w->second.depth, matched, at_end);
}

}  // namespace fahv::transport
