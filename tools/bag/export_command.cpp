#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>

#include "commands.hpp"
#include "fahv/app/output_path.hpp"
#include "fahv/recording/cdr_decoder.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/rosbag2_metadata.hpp"

namespace fahv::bag {
namespace {

using namespace fahv::recording;

// "/fahv/plant/state" -> "fahv_plant_state.csv"
std::string csv_name(const std::string& topic) {
  std::string s = topic;
  while (!s.empty() && s.front() == '/') s.erase(s.begin());
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return (s.empty() ? std::string("topic") : s) + ".csv";
}

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n\r") == std::string::npos &&
      (v.empty() || (v.front() != ' ' && v.back() != ' ')))
    return v;
  std::string q = "\"";
  for (char c : v) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

std::string log_seconds(std::uint64_t ns) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%llu.%09llu", static_cast<unsigned long long>(ns / 1000000000ULL),
                static_cast<unsigned long long>(ns % 1000000000ULL));
  return buf;
}

struct TopicOut {
  std::string topic;
  std::filesystem::path path;
  std::unique_ptr<CdrFlattener> flattener;
  std::ofstream file;
  std::uint64_t rows = 0;
};

}  // namespace

namespace {

int export_csv(const std::filesystem::path& file, const std::filesystem::path& dir,
               const std::vector<std::string>& topics, bool force_recovery, std::ostream& out,
               std::map<std::string, std::unique_ptr<TopicOut>>& by_topic) {
  app::require_writable_dir("--csv", dir);
  const McapReader reader(file, force_recovery ? ReadMode::force_recovery : ReadMode::automatic);
  const McapSummary& s = reader.summary();
  if (s.source == SummarySource::recovery)
    out << "note: '" << file.string() << "' has no valid summary (" << s.recovery_reason
        << "); exporting what the recovery scan found.\n";
  // log_time [s] is the simulated time: the log time minus the run's time base
  // (recordings without one have log time = simulated time).
  const std::uint64_t base = time_base_ns(s).value_or(0);
  const std::set<std::string> wanted(topics.begin(), topics.end());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("Cannot create the CSV folder '" + dir.string() +
                             "': " + ec.message() + ".");

  std::map<std::uint16_t, TopicOut*> by_channel;
  for (const auto& [id, ch] : s.channels) {
    if (!wanted.empty() && !wanted.count(ch.topic)) continue;
    const auto sit = s.schemas.find(ch.schema_id);
    if (sit == s.schemas.end() || sit->second.encoding != "ros2msg" ||
        ch.message_encoding != "cdr") {
      out << "skipping topic " << ch.topic << " of '" << file.string()
          << "': only ros2msg schemas with cdr messages are exported.\n";
      continue;
    }
    auto& slot = by_topic[ch.topic];
    if (!slot) {
      slot = std::make_unique<TopicOut>();
      slot->topic = ch.topic;
      slot->path = dir / csv_name(ch.topic);
      try {
        slot->flattener = std::make_unique<CdrFlattener>(
            parse_ros2msg_schema(sit->second.name, sit->second.data));
      } catch (const std::exception& e) {
        throw std::runtime_error("Cannot parse the schema '" + sit->second.name + "' of topic " +
                                 ch.topic + " in '" + file.string() + "': " + e.what());
      }
      slot->file.open(slot->path, std::ios::binary | std::ios::trunc);
      if (!slot->file)
        throw std::runtime_error("Cannot create the CSV file '" + slot->path.string() + "'.");
      slot->file << "log_time [s]";
      for (const auto& c : slot->flattener->columns()) slot->file << ',' << csv_field(c.header());
      slot->file << '\n';
    }
    by_channel[id] = slot.get();
  }
  for (const auto& t : wanted)
    if (!by_topic.count(t))
      throw std::runtime_error("The recording '" + file.string() + "' has no topic " + t + ".");

  std::vector<FieldValue> values;
  std::string line;
  reader.for_each_message([&](const MessageView& m) {
    const auto it = by_channel.find(m.channel_id);
    if (it == by_channel.end()) return;
    TopicOut& t = *it->second;
    try {
      t.flattener->decode(m.data, values);
    } catch (const std::exception& e) {
      throw std::runtime_error("Cannot decode message " + std::to_string(t.rows + 1) +
                               " (sequence " + std::to_string(m.sequence) + ") of topic " +
                               t.topic + " in '" + file.string() + "': " + e.what());
    }
    line = log_seconds(m.log_time >= base ? m.log_time - base : 0);
    for (const auto& v : values) {
      line += ',';
      line += std::holds_alternative<std::string>(v) ? csv_field(std::get<std::string>(v))
                                                     : format_value(v);
    }
    line += '\n';
    t.file << line;
    if (!t.file)  // a full disk: stop at once, the caller removes the files
      throw std::runtime_error("Cannot write the CSV file '" + t.path.string() + "' (row " +
                               std::to_string(t.rows + 1) + ").");
    ++t.rows;
  });
  for (auto& [topic, t] : by_topic) {
    t->file.close();
    if (!t->file) throw std::runtime_error("Cannot write the CSV file '" + t->path.string() + "'.");
    out << topic << " -> " << t->path.string() << " (" << t->rows << " rows, "
        << t->flattener->columns().size() + 1 << " columns)\n";
  }
  return 0;
}

}  // namespace

int run_export(const std::filesystem::path& file, const std::filesystem::path& dir,
               const std::vector<std::string>& topics, bool force_recovery, std::ostream& out) {
  std::map<std::string, std::unique_ptr<TopicOut>> by_topic;
  try {
    return export_csv(file, dir, topics, force_recovery, out, by_topic);
  } catch (const std::exception& e) {
    // No CSV file is left cut short: every file this export created goes.
    std::string removed;
    for (auto& [topic, t] : by_topic) {
      if (!t) continue;
      t->file.close();
      std::error_code ec;
      if (std::filesystem::remove(t->path, ec)) removed += " " + t->path.filename().string();
    }
    if (removed.empty()) throw;
    throw std::runtime_error(std::string(e.what()) +
                             " Removed the incomplete CSV files:" + removed + ".");
  }
}

}  // namespace fahv::bag
