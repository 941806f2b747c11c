// A full-precision per-step trace (CSV, %.17g) of everything the lockstep loop
// exchanged: the plant node and the in-process runner write the same format,
// so a distributed run can be compared with an in-process run step by step.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "fahv/flight/samples.hpp"

namespace fahv::flight {

class TraceWriter {
 public:
  explicit TraceWriter(const std::filesystem::path& file);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  /// One row: state and reference of step k and, if given, the control of step k.
  /// Throws std::runtime_error naming the file and the system's reason
  /// (strerror: "No space left on device", ...) when a write fails.
  void write(const StateSample& x, const ReferenceSample& r, const ControlSample* u);
  /// Flushes and closes; throws like write() when the last rows cannot be written.
  void close();

 private:
  [[noreturn]] void fail(int err) const;

  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
};

struct Trace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  ///< NaN where a row has no control
};
Trace read_trace(const std::filesystem::path& file);

}  // namespace fahv::flight
