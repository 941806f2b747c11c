#include "fahv/transport/reader_losses.hpp"

#include <algorithm>
#include <set>

namespace fahv::transport {

void ReaderLosses::on_match(const ReaderGuid& reader, std::int64_t written) {
  auto [it, fresh] = entries_.try_emplace(reader);
  if (!fresh) return;  // matched again, or its ACKNACK came first
  it->second.first_written = written;
  it->second.base = written + 1;
}

void ReaderLosses::on_unmatch(const ReaderGuid& reader, std::int64_t written, std::int64_t depth) {
  const auto it = entries_.find(reader);
  if (it == entries_.end() || it->second.gone_at >= 0) return;
  Entry& e = it->second;
  const std::int64_t acked_to = std::max(e.base - 1, e.first_written);
  if (written - depth > acked_to) e.missed += written - depth - acked_to;
  e.base = std::max(e.base, written - depth + 1);
  e.gone_at = written;
}

void ReaderLosses::on_ack(const ReaderGuid& reader, std::int64_t base, std::int64_t written,
                          std::int64_t depth) {
  auto [it, fresh] = entries_.try_emplace(reader);
  Entry& e = it->second;
  if (fresh) {
    // Owed what is written from now on; a late joiner's first ACKNACK may
    // start anywhere (the writer tells it where its history starts).
    e.first_written = written;
    e.base = base;
    return;
  }
  if (e.gone_at >= 0 || base <= e.base) return;  // gone, nothing new, or a late ACKNACK
  // Newly acknowledged: [e.base, base). Those that had left the history
  // (sequence number <= written - depth) were never received.
  const std::int64_t removed = written - depth;
  const std::int64_t owed_from = e.first_written + 1;
  const std::int64_t lo = std::max(e.base, owed_from);
  const std::int64_t hi = std::min(base - 1, removed);
  if (hi >= lo) e.missed += hi - lo + 1;
  e.base = base;
}

std::vector<ReaderLoss> ReaderLosses::losses(std::int64_t written, std::int64_t depth,
                                             const std::vector<ReaderGuid>& matched,
                                             bool at_end) const {
  const std::set<ReaderGuid> now(matched.begin(), matched.end());
  std::vector<ReaderLoss> out;
  out.reserve(entries_.size());
  for (const auto& [guid, e] : entries_) {
    ReaderLoss l;
    l.reader = guid;
    l.first = e.first_written + 1;
    l.owed = (e.gone_at >= 0 ? e.gone_at : written) - e.first_written;
    l.matched = e.gone_at < 0 && now.contains(guid);
    l.missed = e.missed;
    if (l.matched) {
      const std::int64_t acked_to = std::max(e.base - 1, e.first_written);
      const std::int64_t gone = at_end ? written : written - depth;  // out of its reach
      if (gone > acked_to) l.missed += gone - acked_to;
    }
    out.push_back(l);
  }
  return out;
}

}  // namespace fahv::transport
