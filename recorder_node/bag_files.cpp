#include "bag_files.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "fahv/recording/rosbag2_metadata.hpp"

namespace fahv::recorder_node {
namespace {

namespace rec = fahv::recording;

rec::BagInfo bag_info(const rec::McapWriter& writer, std::uint64_t epoch_ns,
                      const std::map<std::string, std::string>& custom) {
  rec::BagInfo info = rec::bag_info_from_mcap(
      writer.schemas(), writer.channels(), writer.statistics(), writer.path().filename().string());
  info.custom_data.insert(custom.begin(), custom.end());
  info.custom_data[rec::kTimeBaseKey] = std::to_string(epoch_ns);
  info.custom_data["time_base"] =
      "log time = sim_time_epoch_ns + simulated time; header stamps = simulated time";
  return info;
}

}  // namespace

std::uint64_t wall_clock_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

std::filesystem::path metadata_yaml_path(const std::filesystem::path& mcap) {
  return mcap.parent_path() / "metadata.yaml";
}

void check_metadata_yaml_free(const std::filesystem::path& mcap, bool overwrite) {
  const auto yaml = metadata_yaml_path(mcap);
  std::error_code ec;
  if (!overwrite && std::filesystem::exists(yaml, ec))
    throw rec::McapError("Cannot make '" + mcap.parent_path().string() + "' a bag folder: '" +
                             yaml.string() + "' exists (pass --overwrite to replace it).",
                         std::error_code(EEXIST, std::generic_category()));
}

void add_time_base_record(rec::McapWriter& writer, std::uint64_t epoch_ns) {
  writer.add_metadata(rec::kTimeBaseRecord, {{rec::kTimeBaseKey, std::to_string(epoch_ns)}});
}

void add_rosbag2_record(rec::McapWriter& writer, std::uint64_t epoch_ns,
                        const std::map<std::string, std::string>& custom) {
  writer.add_metadata(rec::kRosbag2MetadataName,
                      rec::rosbag2_metadata_record(bag_info(writer, epoch_ns, custom)));
}

void write_metadata_yaml(const rec::McapWriter& writer, std::uint64_t epoch_ns,
                         const std::map<std::string, std::string>& custom) {
  const auto yaml = metadata_yaml_path(writer.path());
  const auto tmp = yaml.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << rec::metadata_yaml_file(bag_info(writer, epoch_ns, custom));
    out.flush();
    if (!out) throw std::runtime_error("Cannot write '" + tmp + "'.");
  }
  if (std::rename(tmp.c_str(), yaml.c_str()) != 0)
    throw std::runtime_error("Cannot rename '" + tmp + "' to '" + yaml.string() +
                             "': " + std::strerror(errno) + ".");
}

}  // namespace fahv::recorder_node
