// fahv_bag recover IN OUT: rewrites what a readable prefix of IN holds (a
// recording cut by kill -9 has no summary and no footer, and its last chunk may
// be incomplete) as a complete MCAP file: every schema, channel and message the
// scan finds, in file order, with their sequence numbers and times, chunked,
// indexed and closed with the summary section and footer.
#include <map>
#include <ostream>

#include "commands.hpp"
#include "fahv/app/output_path.hpp"
#include "fahv/config/yaml_reader.hpp"
#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/mcap_writer.hpp"

namespace fahv::bag {

int run_recover(const std::filesystem::path& in, const std::filesystem::path& out_file,
                std::ostream& out) {
  using namespace fahv::recording;
  std::error_code ec;
  if (std::filesystem::equivalent(in, out_file, ec))
    throw config::ConfigError("recover: OUT '" + out_file.string() +
                              "' is the input itself; expected another file");
  app::require_writable_file("recover: OUT", out_file, /*may_exist=*/false);
  const McapReader reader(in, ReadMode::automatic);
  const McapSummary& s = reader.summary();

  McapWriterOptions options;
  if (!s.profile.empty()) options.profile = s.profile;
  try {
    McapWriter writer(out_file, options);
    std::map<std::uint16_t, std::uint16_t> schema_id{{0, 0}};
    for (const auto& [id, x] : s.schemas)
      schema_id[id] = writer.add_schema(x.name, x.encoding, x.data);
    std::map<std::uint16_t, std::uint16_t> channel_id;
    for (const auto& [id, c] : s.channels) {
      const auto sid = schema_id.find(c.schema_id);
      channel_id[id] = writer.add_channel(sid == schema_id.end() ? 0 : sid->second, c.topic,
                                          c.message_encoding, c.metadata);
    }
    std::uint64_t n = 0;
    reader.for_each_message([&](const MessageView& m) {
      const auto it = channel_id.find(m.channel_id);
      if (it == channel_id.end()) return;  // a message of an unknown channel is not kept
      writer.write(it->second, m.sequence, m.log_time, m.publish_time, m.data);
      ++n;
    });
    writer.close();
    out << "recovered " << n << " messages on " << s.channels.size() << " channels from '"
        << in.string() << "'";
    if (s.source == SummarySource::recovery)
      out << " (" << s.readable_bytes << " of " << s.file_size
          << " bytes readable: " << s.recovery_reason << ")";
    out << " into '" << out_file.string() << "' (indexed, with summary and footer)\n";
  } catch (...) {
    std::filesystem::remove(out_file, ec);  // no half-written output
    throw;
  }
  return 0;
}

}  // namespace fahv::bag
