#pragma once
// Which samples the recorder records: it checks its sources as the nodes check
// their peers (node/peer_guard.hpp, transport::EndpointCore's intruder check).
// No DDS here: the recorder hands in what discovery said of each writer and
// the step of each sample; this class decides, counts and words the reports.
//
// A writer on a feed (a topic the recorder reads) is admitted once, when it
// matches; writers are taken in match order, so the first is the flight's, as
// the nodes decide. It is refused unless
//   * its participant announced this flight's id (USER_DATA "flight=ID",
//     transport::PeerIdentity) and, under DDS-Security, authenticated;
//   * its participant name is the feed's publisher (TopicInfo::publisher) or
//     the feed's rescuer (the lockstep peer that re-sends what a lost
//     publisher had not sent, node/rescue_feed.hpp);
//   * its partitions, when discovery reported them, are the flight's
//     observable ones: "" and "fahv.ID", nothing else (no wildcard);
//   * no writer of the same role was admitted on the feed before it (a second
//     one is an intruder).
// A refused writer's samples are counted, never recorded. An admitted
// writer's samples with a step (fahvsim types but /clock) are refused and
// counted when
//   * step > last_step (beyond the flight's horizon);
//   * step <= the last step that writer sent and that passed (not increasing
//     as the feed's own writer sends them);
//   * step > max_lead + the highest step recorded on any other feed (far
//     ahead of the flight).
// A step at or below the feed's last recorded one is a repeat (a rescue
// overlapping what the publisher had sent): left out and counted apart.
// A rescuer's samples are held (the caller keeps them) until the feed's
// publisher is lost; held samples never released are refused.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fahv::recording {

/// What the recorder learned of a writer when it matched.
struct WriterFacts {
  std::string guid;              ///< writer GUID, "PREFIX|ENTITY"
  bool discovered = false;       ///< its participant is known (participant discovery)
  bool trusted = true;           ///< authenticated (DDS-Security), or no security
  std::string participant;       ///< participant name
  std::string flight;            ///< flight id it announced; empty: not a fahvsim participant
  std::string host = "?";        ///< host name it announced
  long pid = 0;                  ///< process id it announced
  std::string participant_guid;  ///< participant GUID prefix
  bool partitions_known = false;
  std::vector<std::string> partitions;
  /// "writer G of plant_node (host h, pid p)"
  std::string describe() const;
};

struct FeedSpec {
  std::string topic;      ///< the topic the reader subscribes to (ROS name)
  std::string publisher;  ///< the node that publishes it (TopicInfo::publisher)
  std::string rescuer;    ///< the node that may re-send a lost publisher's samples; empty: none
  bool stepped = false;   ///< samples carry a step number
};

struct SourceLimits {
  std::uint64_t last_step = 0;  ///< steps above are beyond the flight's horizon
  std::uint64_t max_lead = 0;   ///< steps ahead of the other feeds' highest recorded step
  std::uint64_t max_held = 0;   ///< rescue samples held per rescuer (what a survivor keeps)
};

enum class Role { publisher, rescuer, refused };

enum class Verdict {
  record,    ///< write it
  repeated,  ///< a step already recorded on the feed: left out
  held,      ///< a rescuer's sample while the publisher is alive: keep it, check() again later
  refused,   ///< counted, not recorded
};

/// One writer on one feed, and what became of its samples.
struct SourceReport {
  std::size_t feed = 0;
  std::string topic;
  WriterFacts writer;
  Role role = Role::refused;
  std::string reason;  ///< why the first sample (or the writer) was refused; empty: never
  std::uint64_t recorded = 0, repeated = 0, refused = 0, held = 0;
  std::optional<std::uint64_t> last_sent;  ///< the last step it sent that passed
  /// Refused only because its participant was not discovered or had not
  /// authenticated yet when it matched: admit() looks again.
  bool provisional = false;
  /// "topic=...; writer=...; participant=...; host=...; pid=...; role=...; recorded=N; ..."
  std::string summary_line() const;
};

class SourceCheck {
 public:
  /// Throws std::invalid_argument naming the value when flight_id is empty.
  SourceCheck(std::string flight_id, SourceLimits limits);

  std::size_t add_feed(FeedSpec spec);
  const FeedSpec& feed(std::size_t feed) const { return feeds_.at(feed).spec; }

  /// A writer matched on `feed` (call in match order). Returns its source
  /// index; a writer already seen returns the same one, decided again if it
  /// was provisional (SourceReport::provisional) and `facts` now know more.
  std::size_t admit(std::size_t feed, const WriterFacts& facts);
  /// The source of writer `guid` on `feed`, if it was admitted (or refused).
  std::optional<std::size_t> find(std::size_t feed, const std::string& guid) const;

  /// One sample of `source`; `step` for stepped feeds (nothing: a message too
  /// short to hold one, refused). Counts it.
  Verdict check(std::size_t source, std::optional<std::uint64_t> step);
  /// A message of `source` that could not be read (a batch that does not
  /// deserialize, or holds more than 64 samples): refused, counted as one.
  void refuse_message(std::size_t source, const std::string& why);
  /// The feed's publisher was lost: its rescuer's held and later samples pass.
  void publisher_lost(std::size_t feed);
  bool is_publisher_lost(std::size_t feed) const { return feeds_.at(feed).publisher_lost; }
  /// The participant GUID prefix of the feed's admitted publisher, if any.
  std::optional<std::string> publisher_participant(std::size_t feed) const;
  /// The run is over and `n` held samples of `source` were never released.
  void refuse_held(std::size_t source, std::uint64_t n);

  /// Reports not printed yet (once per source: the first refusal), each a
  /// sentence naming the topic, the writer, its participant and why.
  std::vector<std::string> take_notes();
  const std::vector<SourceReport>& sources() const { return sources_; }
  std::uint64_t refused_total() const;
  std::uint64_t repeated(std::size_t feed) const;

 private:
  struct Feed {
    FeedSpec spec;
    std::optional<std::uint64_t> last_recorded;
    std::optional<std::size_t> publisher, rescuer;  ///< admitted sources
    bool publisher_lost = false;
  };
  std::string admission_refusal(const Feed& f, const WriterFacts& w, Role& role) const;
  std::optional<std::string> step_refusal(const SourceReport& s, std::uint64_t step) const;
  void refuse(SourceReport& s, const std::string& why, std::uint64_t n = 1);

  std::string flight_id_;
  SourceLimits limits_;
  std::vector<Feed> feeds_;
  std::vector<SourceReport> sources_;
  std::vector<std::string> notes_;
};

std::string_view to_string(Role role);

}  // namespace fahv::recording
