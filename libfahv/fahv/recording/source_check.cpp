#include "fahv/recording/source_check.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <utility>

namespace fahv::recording {

std::string_view to_string(Role role) {
  switch (role) {
    case Role::publisher:
      return "publisher";
    case Role::rescuer:
      return "rescuer";
    case Role::refused:
      return "refused";
  }
  return "?";
}

std::string WriterFacts::describe() const {
  std::string who = participant.empty() ? "<unnamed participant>" : participant;
  if (!discovered) return "writer " + guid + " of an undiscovered participant";
  if (flight.empty())
    return "writer " + guid + " of " + who + " (not a fahvsim participant, GUID prefix " +
           participant_guid + ")";
  return "writer " + guid + " of " + who + " (host " + host + ", pid " + std::to_string(pid) + ")";
}

std::string SourceReport::summary_line() const {
  std::string line =
      "topic=" + topic + "; writer=" + writer.guid + "; participant=" + writer.participant +
      "; host=" + writer.host + "; pid=" + std::to_string(writer.pid) +
      "; flight=" + writer.flight + "; role=" + std::string(to_string(role)) +
      "; recorded=" + std::to_string(recorded) + "; repeated=" + std::to_string(repeated) +
      "; refused=" + std::to_string(refused);
  if (!reason.empty()) line += "; reason=" + reason;
  return line;
}

SourceCheck::SourceCheck(std::string flight_id, SourceLimits limits)
    : flight_id_(std::move(flight_id)), limits_(limits) {
  if (flight_id_.empty())
    throw std::invalid_argument("SourceCheck: flight id '': expected the flight's id");
}

std::size_t SourceCheck::add_feed(FeedSpec spec) {
  feeds_.push_back(Feed{std::move(spec), std::nullopt, std::nullopt, std::nullopt, false});
  return feeds_.size() - 1;
}

std::optional<std::size_t> SourceCheck::find(std::size_t feed, const std::string& guid) const {
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (sources_[i].feed == feed && sources_[i].writer.guid == guid) return i;
  }
  return std::nullopt;
}

// Why `w` may not write on `f` (empty: it may, as `role`).
std::string SourceCheck::admission_refusal(const Feed& f, const WriterFacts& w, Role& role) const {
  role = Role::refused;
  if (!w.discovered) return "its participant was never discovered (no identity)";
  if (!w.trusted) return "its participant has not authenticated (DDS-Security)";
  if (w.flight.empty())
    return "its participant is not a fahvsim node (no flight id in its user data)";
  if (w.flight != flight_id_)
    return "its participant announces flight '" + w.flight + "', not this flight's '" + flight_id_ +
           "'";
  if (w.participant == f.spec.publisher) {
    role = Role::publisher;
  } else if (!f.spec.rescuer.empty() && w.participant == f.spec.rescuer) {
    role = Role::rescuer;
  } else {
    return "participant '" + w.participant + "' does not publish " + f.spec.topic +
           " (its publisher is " + f.spec.publisher +
           (f.spec.rescuer.empty() ? std::string() : ", its rescuer " + f.spec.rescuer) + ")";
  }
  if (w.partitions_known) {
    const std::string flight_partition = "fahv." + flight_id_;
    for (const std::string& p : w.partitions) {
      if (p != "" && p != flight_partition) {
        const Role wanted = role;
        role = Role::refused;
        return "its partition '" + p + "' is not this flight's (a " +
               std::string(to_string(wanted)) + " writes in '' and '" + flight_partition +
               "' only, no wildcard)";
      }
    }
  }
  const std::optional<std::size_t>& holder = role == Role::publisher ? f.publisher : f.rescuer;
  if (holder) {
    const Role wanted = role;
    role = Role::refused;
    return "intruder: a second " + std::string(to_string(wanted)) + " of " + f.spec.topic +
           " in flight " + flight_id_ + "; the flight's is " + sources_[*holder].writer.describe();
  }
  return {};
}

std::size_t SourceCheck::admit(std::size_t feed, const WriterFacts& facts) {
  Feed& f = feeds_.at(feed);
  std::optional<std::size_t> index = find(feed, facts.guid);
  if (index && (!sources_[*index].provisional || !facts.discovered || !facts.trusted))
    return *index;
  if (!index) {
    SourceReport s;
    s.feed = feed;
    s.topic = f.spec.topic;
    sources_.push_back(std::move(s));
    index = sources_.size() - 1;
  }
  SourceReport& s = sources_[*index];
  s.writer = facts;
  const std::string why = admission_refusal(f, facts, s.role);
  // Who a participant is may come a moment after its writer matched (its
  // authentication under DDS-Security): not known yet is not a verdict.
  s.provisional = !facts.discovered || !facts.trusted;
  if (s.role == Role::publisher) f.publisher = *index;
  if (s.role == Role::rescuer) f.rescuer = *index;
  if (!why.empty() && !s.provisional && s.reason.empty()) {
    s.reason = why;
    notes_.push_back("refusing every sample on " + f.spec.topic + " from " + facts.describe() +
                     ": " + why + "; they are counted in the recording's fahvsim_sources record");
  }
  return *index;
}

std::optional<std::string> SourceCheck::step_refusal(const SourceReport& s,
                                                     std::uint64_t step) const {
  if (step > limits_.last_step)
    return "step " + std::to_string(step) + " is beyond the flight's last step " +
           std::to_string(limits_.last_step);
  if (s.last_sent && step <= *s.last_sent)
    return "step " + std::to_string(step) + " after step " + std::to_string(*s.last_sent) +
           " from the same writer (its steps must increase)";
  std::uint64_t ahead_of = 0;
  for (std::size_t i = 0; i < feeds_.size(); ++i) {
    if (i != s.feed && feeds_[i].last_recorded)
      ahead_of = std::max(ahead_of, *feeds_[i].last_recorded);
  }
  if (step > ahead_of + limits_.max_lead)
    return "step " + std::to_string(step) + " is more than " + std::to_string(limits_.max_lead) +
           " steps ahead of the flight (the other feeds are at step " + std::to_string(ahead_of) +
           ")";
  return std::nullopt;
}

void SourceCheck::refuse(SourceReport& s, const std::string& why, std::uint64_t n) {
  s.refused += n;
  if (!s.reason.empty()) return;  // reported once per source
  s.reason = why;
  notes_.push_back("refusing samples on " + s.topic + " from " + s.writer.describe() + ": " + why +
                   "; every refused sample is counted in the recording's fahvsim_sources record");
}

Verdict SourceCheck::check(std::size_t source, std::optional<std::uint64_t> step) {
  SourceReport& s = sources_.at(source);
  Feed& f = feeds_.at(s.feed);
  if (s.role == Role::refused) {
    if (s.provisional) {  // still unknown when its sample came: that is the verdict
      Role role = Role::refused;
      refuse(s, admission_refusal(f, s.writer, role));
    } else {
      ++s.refused;
    }
    return Verdict::refused;
  }
  if (s.role == Role::rescuer && !f.publisher_lost) {
    if (s.held >= limits_.max_held) {
      refuse(s, "more rescued samples (" + std::to_string(s.held + 1) +
                    ") than a survivor keeps (" + std::to_string(limits_.max_held) +
                    ") while the feed's publisher is alive");
      return Verdict::refused;
    }
    ++s.held;
    return Verdict::held;
  }
  if (s.role == Role::rescuer && s.held > 0) --s.held;  // a held sample checked again
  if (f.spec.stepped) {
    if (!step) {
      refuse(s, "a message too short to hold its step");
      return Verdict::refused;
    }
    if (auto why = step_refusal(s, *step)) {
      refuse(s, *why);
      return Verdict::refused;
    }
    s.last_sent = step;
    if (f.last_recorded && *step <= *f.last_recorded) {
      ++s.repeated;
      return Verdict::repeated;
    }
    f.last_recorded = step;
  }
  ++s.recorded;
  return Verdict::record;
}

void SourceCheck::refuse_message(std::size_t source, const std::string& why) {
  refuse(sources_.at(source), "an unreadable message (" + why + ")");
}

void SourceCheck::publisher_lost(std::size_t feed) {
  feeds_.at(feed).publisher_lost = true;
}

std::optional<std::string> SourceCheck::publisher_participant(std::size_t feed) const {
  const Feed& f = feeds_.at(feed);
  if (!f.publisher) return std::nullopt;
  return sources_[*f.publisher].writer.participant_guid;
}

void SourceCheck::refuse_held(std::size_t source, std::uint64_t n) {
  if (n == 0) return;
  SourceReport& s = sources_.at(source);
  s.held -= std::min(s.held, n);
  refuse(s,
         "rescued samples sent while the feed's publisher was alive (a survivor re-sends " +
             std::string("only after its peer is lost)"),
         n);
}

std::vector<std::string> SourceCheck::take_notes() {
  return std::exchange(notes_, {});
}

std::uint64_t SourceCheck::refused_total() const {
  std::uint64_t n = 0;
  for (const auto& s : sources_) n += s.refused;
  return n;
}

std::uint64_t SourceCheck::repeated(std::size_t feed) const {
  std::uint64_t n = 0;
  for (const auto& s : sources_) {
    if (s.feed == feed) n += s.repeated;
  }
  return n;
}

}  // namespace fahv::recording
