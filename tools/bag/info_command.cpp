#include <algorithm>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "commands.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/rosbag2_metadata.hpp"

namespace fahv::bag {
namespace {

std::string seconds(std::uint64_t ns) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu.%09llu s",
                static_cast<unsigned long long>(ns / 1000000000ULL),
                static_cast<unsigned long long>(ns % 1000000000ULL));
  return buf;
}

std::string human_size(std::uint64_t bytes) {
  std::ostringstream s;
  const char* units[] = {"B", "KiB", "MiB", "GiB"};
  double v = static_cast<double>(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 3) {
    v /= 1024.0;
    ++u;
  }
  s << std::fixed << std::setprecision(u == 0 ? 0 : 1) << v << ' ' << units[u];
  return s.str();
}

// "2026-12-16T04:05:06.123456789Z"
std::string utc(std::uint64_t ns) {
  const std::time_t t = static_cast<std::time_t>(ns / 1000000000ULL);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%09lluZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<unsigned long long>(ns % 1000000000ULL));
  return buf;
}

}  // namespace

int run_info(const std::filesystem::path& file, bool force_recovery, std::ostream& out) {
  using namespace fahv::recording;
  const McapReader reader(file, force_recovery ? ReadMode::force_recovery : ReadMode::automatic);
  const McapSummary& s = reader.summary();
  const Statistics& st = s.statistics;
  const auto w = std::setw(19);
  out << std::left;
  out << w << "Files:" << file.string() << '\n';
  out << w << "Bag size:" << human_size(s.file_size) << '\n';
  out << w << "Storage id:"
      << "mcap" << '\n';
  out << w << "Profile:" << s.profile << '\n';
  out << w << "Library:" << s.library << '\n';
  switch (s.source) {
    case SummarySource::summary:
      out << w << "Read from:"
          << "summary section (file closed properly)\n";
      break;
    case SummarySource::scan:
      out << w << "Read from:"
          << "scan of the data section (" << s.recovery_reason << ")\n";
      break;
    case SummarySource::recovery:
      out << w << "Read from:"
          << "RECOVERY scan (" << s.recovery_reason << "); " << s.readable_bytes << " of "
          << s.file_size << " bytes readable\n";
      break;
  }
  const std::uint64_t duration = st.message_count ? st.message_end_time - st.message_start_time : 0;
  out << w << "Duration:" << seconds(duration) << '\n';
  out << w << "Start:" << seconds(st.message_start_time) << " (log_time " << st.message_start_time
      << " ns)\n";
  out << w << "End:" << seconds(st.message_end_time) << " (log_time " << st.message_end_time
      << " ns)\n";
  if (const auto base = time_base_ns(s)) {
    out << w << "Time base:" << utc(*base) << " (log time = this + simulated time)\n";
    if (st.message_count)
      out << w << "Simulated time:"
          << seconds(st.message_start_time - std::min(*base, st.message_start_time)) << " to "
          << seconds(st.message_end_time - std::min(*base, st.message_end_time)) << '\n';
  }
  if (const Metadata* m = find_metadata(s, kRosbag2MetadataName)) {
    const auto it = m->metadata.find("ROS_DISTRO");
    out << w << "rosbag2 record:"
        << "ROS_DISTRO " << (it == m->metadata.end() ? std::string("(none)") : it->second)
        << (m->metadata.count("serialized_metadata") ? ", serialized_metadata" : "") << '\n';
  }
  out << w << "Messages:" << st.message_count << '\n';
  std::string comp;
  for (const auto& [name, n] : s.chunk_compressions)
    comp += (comp.empty() ? "" : ", ") + (name.empty() ? std::string("none") : name) + ": " +
            std::to_string(n);
  out << w << "Chunks:" << st.chunk_count << (comp.empty() ? "" : " (" + comp + ")") << '\n';
  out << w << "Topic information:";
  bool first = true;
  for (const auto& [id, ch] : s.channels) {
    const auto sit = s.schemas.find(ch.schema_id);
    const auto cit = st.channel_message_counts.find(id);
    if (!first) out << std::setw(19) << "";
    first = false;
    out << "Topic: " << ch.topic
        << " | Type: " << (sit != s.schemas.end() ? sit->second.name : "(none)")
        << " | Count: " << (cit != st.channel_message_counts.end() ? cit->second : 0)
        << " | Serialization Format: " << ch.message_encoding << '\n';
  }
  if (first) out << '\n';
  return 0;
}

}  // namespace fahv::bag
