#pragma once
// Running one computation in a child process, so a computation that takes too long is stopped and
// a crash in it cannot take the caller down (quadra serve's requests, quadra bench's runs).
#include <functional>
#include <string>

#include "apps/studio_api.hpp"

namespace quadra::apps {

/// How a computation run in a child process ended.
struct ChildOutcome {
  enum class Kind { finished, timed_out, died };
  Kind kind = Kind::died;
  std::string payload;  ///< finished: the bytes the job returned
  std::string how;      ///< died: "was killed by signal 11", "exited with status 1"
};

/// Runs job in a forked child and returns the bytes it produced, sent back through a pipe.
/// If it runs longer than max_seconds (wall clock, > 0) the child is killed (timed_out); if it
/// dies first (a crash, out of memory, an escaping exception) the outcome says how.
ChildOutcome run_in_child(const std::function<std::string()>& job, double max_seconds);

/// Runs job in a forked child and returns its response. If it runs longer than max_seconds the
/// child is killed and the answer is 503; if it dies (a crash, out of memory) the answer is 500.
/// Both say so in {"error": …}. max_seconds ≤ 0 runs job in this process (tests, debugging).
StudioResponse call_isolated(const std::function<StudioResponse()>& job, double max_seconds);

}  // namespace quadra::apps
