// One exit-code table for every fahvsim program and scripts/fly.sh (which reads
// it from `fahv_config exit-codes`), so that a script can tell a bad input from
// a failed flight from a lost peer whatever program it started.
#pragma once

#include <array>
#include <string_view>

namespace fahv::app {

enum ExitCode : int {
  kExitOk = 0,            ///< success
  kExitInternal = 1,      ///< unexpected failure (a bug, or an error no other code names)
  kExitUsage = 2,         ///< bad command line or configuration: nothing was flown or written
  kExitRunFailed = 3,     ///< the run started and failed (controller error, output write error)
  kExitRunAborted = 4,    ///< the plant left the model's domain (|alpha| limit, non-finite state)
  kExitPeerLost = 5,      ///< a peer was missing at start-up, lost or silent during the run
  kExitCheckNo = 6,       ///< a check answered no (synthesis_tool --check-fresh: gains stale)
  kExitInterrupted = 130  ///< stopped by SIGINT or SIGTERM
};

struct ExitCodeInfo {
  int code;
  std::string_view name;  ///< shell variable suffix: FAHV_EXIT_<name>
  std::string_view meaning;
};

inline constexpr std::array<ExitCodeInfo, 8> kExitCodes{{
    {kExitOk, "OK", "success"},
    {kExitInternal, "INTERNAL", "unexpected failure"},
    {kExitUsage, "USAGE", "bad command line or configuration; nothing flown or written"},
    {kExitRunFailed, "RUN_FAILED", "the run started and failed"},
    {kExitRunAborted, "RUN_ABORTED", "the plant left the model's domain"},
    {kExitPeerLost, "PEER_LOST", "a peer was missing, lost or silent"},
    {kExitCheckNo, "CHECK_NO", "a check answered no (stale gains)"},
    {kExitInterrupted, "INTERRUPTED", "stopped by SIGINT or SIGTERM"},
}};

}  // namespace fahv::app
