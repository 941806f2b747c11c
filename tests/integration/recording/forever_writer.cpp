// Test helper: writes synthetic fahvsim steps to an MCAP file forever (small
// chunks, each flushed to the file) until it is killed. Prints "started" once
// the file exists.
#include <chrono>
#include <cstdio>
#include <thread>

#include "synthetic_run.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: mcap_forever_writer FILE\n");
    return 2;
  }
  using namespace fahv::recording;
  McapWriterOptions opt;
  opt.chunk_size = 8 * 1024;
  opt.overwrite = true;
  McapWriter writer(argv[1], opt);
  testing::SyntheticRun run(writer);
  std::printf("started\n");
  std::fflush(stdout);
  for (std::uint64_t k = 0;; ++k) {
    run.step(k);
    for (auto& t : run.topics)
      t.messages.clear();  // keep memory flat: expected values are not needed here
    if (k % 50 == 49) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
