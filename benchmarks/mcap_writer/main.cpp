// Writes 300k PlantState-sized CDR messages (133 bytes, realistic slowly
// varying values) with McapWriter for each compression, then reads them back;
// prints messages/s, payload MB/s and the file size.
//   bench_mcap_writer [DIR] [MESSAGES]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fahv/recording/mcap_reader.hpp"
#include "fahv/recording/mcap_writer.hpp"
#include "fahv/recording/msg_schema.hpp"

namespace {

template <typename T>
void put(std::vector<std::byte>& b, T v) {
  while ((b.size() - 4) % sizeof(T) != 0) b.push_back(std::byte{0});
  const std::size_t n = b.size();
  b.resize(n + sizeof(T));
  std::memcpy(b.data() + n, &v, sizeof(T));
}

std::vector<std::byte> plant_state(std::uint64_t k) {
  std::vector<std::byte> b{std::byte{0}, std::byte{1}, std::byte{0}, std::byte{0}};
  const double t = 0.01 * static_cast<double>(k);
  put<std::int32_t>(b, static_cast<std::int32_t>(k / 100));
  put<std::uint32_t>(b, static_cast<std::uint32_t>((k % 100) * 10'000'000));
  put<std::uint64_t>(b, k);
  put<double>(b, t);
  const double x[9] = {85000 + 10 * std::sin(t),
                       7702 + std::cos(t),
                       0.03 + 1e-3 * std::sin(3 * t),
                       0.03,
                       1e-4 * t,
                       0.1 * std::sin(20 * t),
                       2 * std::cos(20 * t),
                       0.05 * std::sin(30 * t),
                       1.5 * std::cos(30 * t)};
  for (double v : x) put<double>(b, v);
  put<double>(b, x[1]);
  put<double>(b, x[0]);
  put<double>(b, 0.2 + 0.01 * std::sin(t));
  put<double>(b, -0.01);
  put<std::uint8_t>(b, 0);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fahv::recording;
  using clock = std::chrono::steady_clock;
  const std::filesystem::path dir = argc > 1 ? argv[1] : std::filesystem::temp_directory_path();
  const std::uint64_t n = argc > 2 ? std::stoull(argv[2]) : 300'000;
  std::vector<std::vector<std::byte>> msgs;
  msgs.reserve(1000);
  for (std::uint64_t k = 0; k < 1000; ++k) msgs.push_back(plant_state(k));
  std::printf("%llu PlantState messages of %zu bytes, 256 KiB chunks\n",
              static_cast<unsigned long long>(n), msgs[0].size());
  std::printf("%-6s %14s %12s %12s %14s\n", "comp", "write msg/s", "write MB/s", "file MB",
              "read msg/s");
  const std::string schema = build_ros2msg_schema(default_idl_dir(), "fahv_msgs/msg/PlantState");
  for (Compression c : {Compression::zstd, Compression::lz4, Compression::none}) {
    const auto file =
        dir / ("bench_mcap_writer_" +
               std::string(c == Compression::none ? "none" : compression_name(c)) + ".mcap");
    McapWriterOptions opt;
    opt.compression = c;
    opt.overwrite = true;
    const auto t0 = clock::now();
    {
      McapWriter w(file, opt);
      const auto ch = w.add_channel(w.add_schema("fahv_msgs/msg/PlantState", "ros2msg", schema),
                                    "/fahv/plant/state", "cdr", {{"offered_qos_profiles", ""}});
      for (std::uint64_t k = 0; k < n; ++k) {
        auto& m = msgs[k % msgs.size()];
        std::memcpy(m.data() + 12, &k, sizeof k);  // step changes every message
        w.write(ch, static_cast<std::uint32_t>(k), k * 10'000'000ULL, k * 10'000'000ULL, m);
      }
      w.close();
    }
    const double wsec = std::chrono::duration<double>(clock::now() - t0).count();
    const auto t1 = clock::now();
    std::uint64_t count = 0;
    McapReader(file).for_each_message([&](const MessageView&) { ++count; });
    const double rsec = std::chrono::duration<double>(clock::now() - t1).count();
    const double payload_mb = static_cast<double>(n * msgs[0].size()) / 1e6;
    std::printf("%-6s %14.0f %12.1f %12.2f %14.0f%s\n",
                c == Compression::none ? "none" : std::string(compression_name(c)).c_str(),
                static_cast<double>(n) / wsec, payload_mb / wsec,
                static_cast<double>(std::filesystem::file_size(file)) / 1e6,
                static_cast<double>(count) / rsec, count == n ? "" : "  READ MISMATCH");
    std::filesystem::remove(file);
  }
  return 0;
}
