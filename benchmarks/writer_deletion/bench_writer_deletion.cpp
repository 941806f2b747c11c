// bench_writer_deletion: does deleting a reliable Fast DDS writer hang?
//
// Fast DDS 2.9 (Debian 12) lacks the fix of eProsima/Fast-DDS PR #4076: while
// a reliable writer is deleted (RTPSWriter::deinit releases its history's
// changes without the writer's mutex), its periodic heartbeat event may be in
// StatefulWriter::add_gaps_for_holes_in_history_, meet a released change
// (sequence number 0) and loop forever. A heartbeat is only due while a
// matched reader has unacknowledged samples; a short heartbeat period makes
// one likelier to run during the deletion.
//
// Each trial runs in two fresh processes: a reader (its own participant,
// fahvsim's lockstep reader QoS) and a writer (fahvsim's lockstep writer QoS:
// reliable, volatile, synchronous; history KEEP_ALL with 8192 slots or
// KEEP_LAST 1; heartbeat period H). Once matched, the writer publishes a
// PlantState every 1 ms; after --publish-ms the reader leaves (its DataReader
// is deleted; or, with --leave kill/stop, its process is killed or frozen and
// the writer keeps it matched until its lease expires); the writer publishes
// --after-ms more, then (wait-for-acks yes) waits up to --ack-timeout-ms for
// every sample to be acknowledged, and deletes its DataWriter and participant.
// The parent counts a trial as a hang when that deletion has not returned
// within --hang-ms (2 s), and kills the writer; it also reports how busy the
// writer was during the wait (a spin uses a whole core).
//
//   bench_writer_deletion [--trials 30] [--heartbeat-ms 1,5,20,100]
//       [--history keep_all|keep_last|both] [--wait-acks yes|no|both]
//       [--leave delete|kill|stop[,...]] [--domain 217] [--publish-ms 200]
//       [--after-ms 50] [--ack-timeout-ms 1000] [--hang-ms 2000]
//
// Prints one table row per cell: heartbeat ms, history, how the reader left,
// wait for acks, trials, hangs, trials whose wait saw every sample
// acknowledged, trials whose reader was still matched when the deletion began
// (only then can a heartbeat be due), median and max deletion time (DataWriter
// and participant) in ms. Exit code 0 when every trial ran (hangs are a result, not an error).
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fahv/transport/network.hpp"
#include "fahv/transport/qos.hpp"
#include "fahv_msgs/msg/PlantState.h"
#include "fahv_msgs/msg/PlantStatePubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr const char* kTopic = "rt/fahv/bench/writer_deletion";

enum class History { keep_all, keep_last };
enum class Leave { del, kill, stop };

const char* name_of(History h) {
  return h == History::keep_all ? "KEEP_ALL" : "KEEP_LAST 1";
}
const char* name_of(Leave l) {
  return l == Leave::del ? "reader deleted" : l == Leave::kill ? "reader killed" : "reader frozen";
}

struct Cell {
  double heartbeat_ms = 20;
  History history = History::keep_all;
  Leave leave = Leave::del;
  bool wait_acks = true;
};

struct Settings {
  int domain = 217;
  int publish_ms = 200;
  int after_ms = 50;
  int ack_timeout_ms = 1000;
  int hang_ms = 2000;
};

// ---- child processes (each makes its own Fast DDS entities after fork) -------

void say(int fd, const std::string& line) {
  const std::string s = line + "\n";
  [[maybe_unused]] const auto n = ::write(fd, s.data(), s.size());
}

// The fahvsim participant QoS: loopback only, 1 s lease, 200 ms announcements.
dds::DomainParticipant* make_participant(int domain, const char* name) {
  dds::DomainParticipantQos pq = dds::PARTICIPANT_QOS_DEFAULT;
  pq.name(name);
  auto& discovery = pq.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = eprosima::fastrtps::Duration_t(1, 0);
  discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(0, 200000000u);
  fahv::transport::apply_network(pq, fahv::transport::NetworkOptions{}, domain);
  return dds::DomainParticipantFactory::get_instance()->create_participant(domain, pq);
}

dds::Topic* make_topic(dds::DomainParticipant* p) {
  dds::TypeSupport type(new fahv_msgs::msg::PlantStatePubSubType());
  type.register_type(p);
  return p->create_topic(kTopic, type.get_type_name(),
                         fahv::transport::topic_qos(fahv::transport::QosProfile::lockstep));
}

class TakeAll : public dds::DataReaderListener {
 public:
  std::atomic<bool> matched{false};
  void on_data_available(dds::DataReader* reader) override {
    fahv_msgs::msg::PlantState s;
    dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
    }
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& s) override {
    if (s.current_count > 0) matched = true;
  }
};

// Reads until told "leave" (a line on `in`): deletes its DataReader, says
// "gone", and keeps its participant until "quit" or the end of `in`.
[[noreturn]] void reader_main(int domain, int in, int out) {
  dds::DomainParticipant* p = make_participant(domain, "wdb_reader");
  if (p == nullptr) {
    say(out, "error cannot create the reader's participant");
    std::_Exit(1);
  }
  dds::Topic* topic = make_topic(p);
  dds::Subscriber* sub = p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  TakeAll listener;
  dds::DataReader* reader = sub->create_datareader(
      topic, fahv::transport::reader_qos(fahv::transport::QosProfile::lockstep), &listener);
  if (reader == nullptr) {
    say(out, "error cannot create the reader");
    std::_Exit(1);
  }
  say(out, "ready");
  for (char c = 0; ::read(in, &c, 1) == 1;) {
    if (c == 'l' && reader != nullptr) {
      sub->delete_datareader(reader);
      reader = nullptr;
      say(out, "gone");
    } else if (c == 'q') {
      break;
    }
  }
  p->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  std::_Exit(0);
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Publishes as described at the top; tells the parent "leave" (make the
// reader leave), "acked 0|1", "deleting", "deleted MS".
[[noreturn]] void writer_main(const Cell& cell, const Settings& st, int out) {
  dds::DomainParticipant* p = make_participant(st.domain, "wdb_writer");
  if (p == nullptr) {
    say(out, "error cannot create the writer's participant");
    std::_Exit(1);
  }
  dds::Topic* topic = make_topic(p);
  dds::Publisher* pub = p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriterQos wq = fahv::transport::writer_qos(fahv::transport::QosProfile::lockstep);
  const auto hb_ns = static_cast<std::int64_t>(std::llround(cell.heartbeat_ms * 1e6));
  wq.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(hb_ns / 1000000000),
                                     static_cast<std::uint32_t>(hb_ns % 1000000000));
  if (cell.history == History::keep_last) {
    wq.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 1;
  }
  dds::DataWriter* writer = pub->create_datawriter(topic, wq);
  if (writer == nullptr) {
    say(out, "error cannot create the writer");
    std::_Exit(1);
  }
  const auto match_deadline = Clock::now() + 10s;
  for (dds::PublicationMatchedStatus m;
       writer->get_publication_matched_status(m), m.current_count < 1;) {
    if (Clock::now() > match_deadline) {
      say(out, "error the reader did not match within 10 s");
      std::_Exit(1);
    }
    std::this_thread::sleep_for(5ms);
  }
  fahv_msgs::msg::PlantState sample;
  std::uint64_t step = 0;
  auto publish_for = [&](int ms) {
    const auto t0 = Clock::now();
    for (auto next = t0; next < t0 + std::chrono::milliseconds(ms); next += 1ms) {
      std::this_thread::sleep_until(next);
      sample.step(step++);
      sample.t(static_cast<double>(step) * 1e-3);
      writer->write(&sample);
    }
  };
  publish_for(st.publish_ms);
  say(out, "leave");
  publish_for(st.after_ms);
  if (cell.wait_acks) {
    const int ms = st.ack_timeout_ms;
    const bool acked = writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
                           ms / 1000, static_cast<std::uint32_t>(ms % 1000) * 1000000u)) ==
                       ReturnCode_t::RETCODE_OK;
    say(out, std::string("acked ") + (acked ? "1" : "0"));
  }
  // Whether the reader that left is still matched (then samples may be
  // unacknowledged and heartbeats due: the race is reachable).
  dds::PublicationMatchedStatus m;
  writer->get_publication_matched_status(m);
  say(out, "deleting " + std::to_string(m.current_count));
  const auto t0 = Clock::now();
  pub->delete_datawriter(writer);
  p->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  char buf[64];
  std::snprintf(buf, sizeof buf, "deleted %.3f", ms_since(t0));
  say(out, buf);
  std::_Exit(0);  // no static destructors: only the deletion above is measured
}

// ---- the parent ----------------------------------------------------------------

struct Child {
  pid_t pid = -1;
  int from = -1;  // its lines
  int to = -1;    // commands to it (reader only)
  std::string buffer;
  // The next complete line, if any (non-blocking read of what is there).
  std::optional<std::string> line() {
    for (;;) {
      if (const auto nl = buffer.find('\n'); nl != std::string::npos) {
        std::string l = buffer.substr(0, nl);
        buffer.erase(0, nl + 1);
        return l;
      }
      char buf[256];
      const auto n = ::read(from, buf, sizeof buf);
      if (n <= 0) return std::nullopt;
      buffer.append(buf, static_cast<std::size_t>(n));
    }
  }
  void end() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
    if (from >= 0) ::close(from);
    if (to >= 0) ::close(to);
    pid = -1;
    from = to = -1;
  }
};

// CPU time (user + system) of a process in seconds, from /proc.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = s.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(s.substr(close + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int i = 3; fields >> f; ++i) {  // field 3 is the state
    if (i == 14) utime = std::stod(f);
    if (i == 15) {
      stime = std::stod(f);
      break;
    }
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

Child spawn(const std::function<void(int in, int out)>& body, bool with_input) {
  int up[2], down[2] = {-1, -1};
  if (::pipe2(up, O_CLOEXEC) != 0 || (with_input && ::pipe2(down, O_CLOEXEC) != 0)) {
    std::perror("pipe");
    std::exit(1);
  }
  Child c;
  const pid_t parent = ::getpid();
  c.pid = ::fork();
  if (c.pid == 0) {
    // A trial's processes never outlive the program (killed, interrupted).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) std::_Exit(1);
    ::close(up[0]);
    if (with_input) ::close(down[1]);
    body(down[0], up[1]);
    std::_Exit(0);
  }
  ::close(up[1]);
  if (with_input) ::close(down[0]);
  ::fcntl(up[0], F_SETFL, O_NONBLOCK);
  c.from = up[0];
  c.to = down[1];
  return c;
}

struct Trial {
  enum class Outcome { finished, hang, error } outcome = Outcome::error;
  double delete_ms = 0;
  bool acked = false;
  bool matched = false;  // the reader still matched when the deletion began
  double cpu_share = 0;  // of the hang window (1.0 = one core busy)
  std::string error;
};

Trial run_trial(const Cell& cell, const Settings& st) {
  Trial t;
  Child reader = spawn([&](int in, int out) { reader_main(st.domain, in, out); }, true);
  Child writer = spawn([&](int, int out) { writer_main(cell, st, out); }, false);
  const auto give_up = Clock::now() + 30s;  // set-up trouble, not a deletion hang
  std::optional<Clock::time_point> deleting;
  double cpu_at_delete = 0;
  bool done = false;
  while (!done) {
    pollfd fds[2] = {{writer.from, POLLIN, 0}, {reader.from, POLLIN, 0}};
    ::poll(fds, 2, 10);
    while (auto l = reader.line()) {
      if (l->rfind("error", 0) == 0) {
        t.error = "reader: " + *l;
        done = true;
      }
    }
    while (auto l = writer.line()) {
      if (*l == "leave") {
        if (cell.leave == Leave::del) say(reader.to, "l");
        if (cell.leave == Leave::kill) ::kill(reader.pid, SIGKILL);
        if (cell.leave == Leave::stop) ::kill(reader.pid, SIGSTOP);
      } else if (l->rfind("acked ", 0) == 0) {
        t.acked = *l == "acked 1";
      } else if (l->rfind("deleting ", 0) == 0) {
        deleting = Clock::now();
        t.matched = *l != "deleting 0";
        cpu_at_delete = cpu_seconds(writer.pid);
      } else if (l->rfind("deleted ", 0) == 0) {
        t.outcome = Trial::Outcome::finished;
        t.delete_ms = std::stod(l->substr(8));
        done = true;
      } else if (l->rfind("error", 0) == 0) {
        t.error = "writer: " + *l;
        done = true;
      }
    }
    if (done) break;
    if (deleting && Clock::now() - *deleting > std::chrono::milliseconds(st.hang_ms)) {
      t.outcome = Trial::Outcome::hang;
      t.cpu_share = (cpu_seconds(writer.pid) - cpu_at_delete) / (st.hang_ms * 1e-3);
      break;
    }
    if (!deleting && Clock::now() > give_up) {
      t.error = "no deletion within 30 s of the start";
      break;
    }
    if (fds[0].revents & POLLHUP && !deleting) {
      t.error = "the writer ended before its deletion";
      break;
    }
  }
  if (reader.pid > 0 && cell.leave == Leave::del) say(reader.to, "q");
  writer.end();
  reader.end();
  return t;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Fast DDS writer deletion after a reader left: hangs per heartbeat period"};
  int trials = 30;
  std::string heartbeats = "1,5,20,100", history = "both", wait_acks = "both", leave = "delete";
  Settings st;
  cli.add_option("--trials", trials, "trials per cell")->check(CLI::PositiveNumber);
  cli.add_option("--heartbeat-ms", heartbeats, "heartbeat periods in ms, comma-separated");
  cli.add_option("--history", history, "writer history")
      ->check(CLI::IsMember({"keep_all", "keep_last", "both"}));
  cli.add_option("--wait-acks", wait_acks, "wait for acknowledgements before the deletion")
      ->check(CLI::IsMember({"yes", "no", "both"}));
  cli.add_option("--leave", leave,
                 "how the reader leaves: delete (its DataReader), kill (SIGKILL), stop "
                 "(SIGSTOP); comma-separated");
  cli.add_option("--domain", st.domain, "DDS domain id")->check(CLI::Range(0, 232));
  cli.add_option("--publish-ms", st.publish_ms, "publishing (1 kHz) before the reader leaves")
      ->check(CLI::PositiveNumber);
  cli.add_option("--after-ms", st.after_ms, "publishing after the reader left")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--ack-timeout-ms", st.ack_timeout_ms, "longest wait for acknowledgements")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--hang-ms", st.hang_ms, "a deletion longer than this is a hang")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(cli, argc, argv);

  std::vector<Cell> cells;
  std::vector<double> hbs;
  for (const auto& h : split(heartbeats)) {
    try {
      hbs.push_back(std::stod(h));
    } catch (const std::exception&) {
      std::fprintf(stderr, "bench_writer_deletion: --heartbeat-ms: '%s' is not a number of ms\n",
                   h.c_str());
      return 2;
    }
    if (!(hbs.back() > 0)) {
      std::fprintf(stderr, "bench_writer_deletion: --heartbeat-ms: %s must be > 0\n", h.c_str());
      return 2;
    }
  }
  std::vector<Leave> leaves;
  for (const auto& l : split(leave)) {
    if (l == "delete")
      leaves.push_back(Leave::del);
    else if (l == "kill")
      leaves.push_back(Leave::kill);
    else if (l == "stop")
      leaves.push_back(Leave::stop);
    else {
      std::fprintf(stderr,
                   "bench_writer_deletion: --leave: '%s' is not one of delete, kill, stop\n",
                   l.c_str());
      return 2;
    }
  }
  for (const Leave l : leaves)
    for (const double hb : hbs)
      for (const History h : {History::keep_all, History::keep_last}) {
        if (history != "both" && (h == History::keep_all) != (history == "keep_all")) continue;
        for (const bool w : {false, true}) {
          if (wait_acks != "both" && w != (wait_acks == "yes")) continue;
          cells.push_back({hb, h, l, w});
        }
      }

  std::printf(
      "# Fast DDS writer deletion (a reliable writer, a reader in another process that "
      "leaves mid-stream)\n# %d trial(s) per cell, 1 kHz, reader leaves after %d ms, "
      "deletion %d ms later, ack wait <= %d ms, hang: deletion > %d ms, domain %d\n",
      trials, st.publish_ms, st.after_ms, st.ack_timeout_ms, st.hang_ms, st.domain);
  std::printf(
      "| heartbeat ms | history | reader | wait for acks | trials | hangs | all acked | "
      "still matched | delete median ms | delete max ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
  int errors = 0;
  for (const Cell& c : cells) {
    int hangs = 0, acked = 0, ran = 0, matched = 0;
    std::vector<double> ms;
    for (int i = 0; i < trials; ++i) {
      const Trial t = run_trial(c, st);
      if (t.outcome == Trial::Outcome::error) {
        ++errors;
        std::fprintf(stderr, "trial %d (heartbeat %g ms, %s, %s, wait %s): %s\n", i + 1,
                     c.heartbeat_ms, name_of(c.history), name_of(c.leave),
                     c.wait_acks ? "yes" : "no", t.error.c_str());
        continue;
      }
      ++ran;
      if (t.acked) ++acked;
      if (t.matched) ++matched;
      if (t.outcome == Trial::Outcome::hang) {
        ++hangs;
        std::fprintf(stderr,
                     "hang: trial %d (heartbeat %g ms, %s, %s, wait %s): the deletion had not "
                     "returned after %d ms; the writer used %.0f %% of a core meanwhile (%s)\n",
                     i + 1, c.heartbeat_ms, name_of(c.history), name_of(c.leave),
                     c.wait_acks ? "yes" : "no", st.hang_ms, 100.0 * t.cpu_share,
                     t.cpu_share > 0.25 ? "busy: spinning" : "idle: blocked");
      } else {
        ms.push_back(t.delete_ms);
      }
    }
    std::sort(ms.begin(), ms.end());
    const std::string median =
        ms.empty() ? "-"
                   : fixed(ms.size() % 2 ? ms[ms.size() / 2]
                                         : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]),
                           1);
    const std::string max = ms.empty() ? "-" : fixed(ms.back(), 1);
    std::printf("| %g | %s | %s | %s | %d | %d | %s | %d | %s | %s |\n", c.heartbeat_ms,
                name_of(c.history), name_of(c.leave), c.wait_acks ? "yes" : "no", ran, hangs,
                c.wait_acks ? std::to_string(acked).c_str() : "-", matched, median.c_str(),
                max.c_str());
    std::fflush(stdout);
  }
  if (errors > 0) std::fprintf(stderr, "bench_writer_deletion: %d trial(s) did not run\n", errors);
  return errors > 0 ? 1 : 0;
}
