#pragma once
// Synthetic fahvsim topics for the recording tests: PlantState, Reference,
// Control and Clock messages hand-serialized as XCDR1 little-endian (no Fast
// DDS), written with McapWriter, plus the flat expected values of each message
// ("x.0", "stamp.sec", ...) to compare with what readers decode.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "fahv/recording/mcap_writer.hpp"
#include "fahv/recording/msg_schema.hpp"

namespace fahv::recording::testing {

// XCDR1 LE writer: encapsulation header 00 01 00 00, alignment relative to after it.
class CdrWriter {
 public:
  CdrWriter() : buf_{std::byte{0}, std::byte{1}, std::byte{0}, std::byte{0}} {}
  template <typename T>
  void put(T v) {
    while ((buf_.size() - 4) % sizeof(T) != 0) buf_.push_back(std::byte{0});
    const std::size_t n = buf_.size();
    buf_.resize(n + sizeof(T));
    std::memcpy(buf_.data() + n, &v, sizeof(T));
  }
  void str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) buf_.push_back(static_cast<std::byte>(c));
    buf_.push_back(std::byte{0});
  }
  const std::vector<std::byte>& bytes() const { return buf_; }

 private:
  std::vector<std::byte> buf_;
};

// One message as the readers should decode it: path -> text of the value
// (integers exact; doubles kept as double for exact comparison).
struct Expected {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> integers;  // decimal text
  std::map<std::string, std::string> strings;
};

struct ExpectedMessage {
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;
  Expected values;
};

struct SyntheticTopic {
  std::string topic;
  std::string type;
  std::uint16_t channel = 0;
  std::vector<ExpectedMessage> messages;
};

inline void stamp(CdrWriter& w, Expected& e, const std::string& prefix, std::int32_t sec,
                  std::uint32_t nsec) {
  w.put<std::int32_t>(sec);
  w.put<std::uint32_t>(nsec);
  e.integers[prefix + ".sec"] = std::to_string(sec);
  e.integers[prefix + ".nanosec"] = std::to_string(nsec);
}

inline void doubles(CdrWriter& w, Expected& e, const std::string& name,
                    const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    w.put<double>(v[i]);
    e.numbers[name + "." + std::to_string(i)] = v[i];
  }
}

inline void uint64_field(CdrWriter& w, Expected& e, const std::string& name, std::uint64_t v) {
  w.put<std::uint64_t>(v);
  e.integers[name] = std::to_string(v);
}

inline void double_field(CdrWriter& w, Expected& e, const std::string& name, double v) {
  w.put<double>(v);
  e.numbers[name] = v;
}

// Writes steps k = 0..n-1 at dt = 0.01 s: plant state, reference (published one
// step ahead: step k+1), control and clock, logged at t_k.
class SyntheticRun {
 public:
  explicit SyntheticRun(McapWriter& w) : writer_(w) {
    const auto idl = default_idl_dir();
    const auto qos = std::string(
        "- history: 3\n  depth: 10\n  reliability: 1\n  durability: 2\n  deadline:\n    sec: "
        "2147483647\n    nsec: 4294967295\n");
    auto add = [&](const std::string& topic, const std::string& type) {
      const auto sid = w.add_schema(type, "ros2msg", build_ros2msg_schema(idl, type));
      SyntheticTopic t;
      t.topic = topic;
      t.type = type;
      t.channel = w.add_channel(sid, topic, "cdr", {{"offered_qos_profiles", qos}});
      topics.push_back(t);
    };
    add("/fahv/plant/state", "fahv_msgs/msg/PlantState");
    add("/fahv/reference", "fahv_msgs/msg/Reference");
    add("/fahv/control", "fahv_msgs/msg/Control");
    add("/clock", "rosgraph_msgs/msg/Clock");
  }

  void step(std::uint64_t k) {
    const double t = 0.01 * static_cast<double>(k);
    const auto ns = k * 10'000'000ULL;
    const auto sec = static_cast<std::int32_t>(ns / 1'000'000'000ULL);
    const auto nsec = static_cast<std::uint32_t>(ns % 1'000'000'000ULL);
    const double kd = static_cast<double>(k);
    {  // PlantState
      CdrWriter w;
      Expected e;
      stamp(w, e, "stamp", sec, nsec);
      uint64_field(w, e, "step", k);
      double_field(w, e, "t", t);
      doubles(w, e, "x",
              {85000.0 + 0.1 * kd, 7702.08 + std::sin(t), 0.0315 + 1e-17 * kd, 0.0315 - 1e-3 * t,
               -1e-4 * t, 0.5 + 1.0 / 3.0, -kd, 1e300, -1e-300});
      doubles(w, e, "y", {7702.08 + std::sin(t), 85000.0 + 0.1 * kd});
      doubles(w, e, "u", {0.2 + t / 7.0, -0.01 * std::cos(t)});
      w.put<std::uint8_t>(static_cast<std::uint8_t>(k % 3));
      e.integers["status"] = std::to_string(k % 3);
      emit(0, k, ns, w, e);
    }
    {  // Reference, one step ahead
      CdrWriter w;
      Expected e;
      stamp(w, e, "stamp", sec, nsec);
      uint64_field(w, e, "step", k + 1);
      double_field(w, e, "t", t + 0.01);
      doubles(w, e, "r", {7702.08 + 0.5 * t, 85000.0 + 0.05 * kd});
      doubles(w, e, "xm", {85000.0, 7702.08, 0.03, 0.03, 0.0, 0.1, 0.2, 0.3, 0.4});
      doubles(w, e, "command", {7802.08, 86000.0});
      emit(1, k, ns, w, e);
    }
    {  // Control
      CdrWriter w;
      Expected e;
      stamp(w, e, "stamp", sec, nsec);
      uint64_field(w, e, "step", k);
      double_field(w, e, "t", t);
      doubles(w, e, "u", {0.2 + t / 7.0, -0.01 * std::cos(t)});
      doubles(w, e, "s", {std::exp(-t), -std::exp(-2.0 * t)});
      double_field(w, e, "rho_hat", 0.1 + 1e-3 * kd);
      const std::string name = "asmc";
      for (std::size_t i = 0; i < 16; ++i) {
        const auto c = static_cast<std::uint8_t>(i < name.size() ? name[i] : 0);
        w.put<std::uint8_t>(c);
        e.integers["controller." + std::to_string(i)] = std::to_string(c);
      }
      emit(2, k, ns, w, e);
    }
    {  // Clock
      CdrWriter w;
      Expected e;
      stamp(w, e, "clock", sec, nsec);
      emit(3, k, ns, w, e);
    }
  }

  std::vector<SyntheticTopic> topics;

 private:
  void emit(std::size_t topic, std::uint64_t k, std::uint64_t ns, const CdrWriter& w, Expected e) {
    auto& t = topics[topic];
    const auto seq = static_cast<std::uint32_t>(k);
    writer_.write(t.channel, seq, ns, ns, w.bytes());
    t.messages.push_back({seq, ns, std::move(e)});
  }
  McapWriter& writer_;
};

}  // namespace fahv::recording::testing
