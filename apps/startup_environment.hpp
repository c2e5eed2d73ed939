#pragma once
// The environment quadra wants its libraries to start in, set by re-executing itself once.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace quadra::apps {

/// Set in the re-executed image (and by users who want no re-exec at all): nothing is added.
inline constexpr const char* kStartupMarker = "QUADRA_STARTUP_ENV";

/// Looks up an environment variable: its value, or nullptr if unset.
using EnvLookup = std::function<const char*(const char*)>;

/// The variables (name, value) quadra sets for its next start, given the environment `env`:
/// - GLIBC_TUNABLES=glibc.malloc.hugetlb=1 unless GLIBC_TUNABLES is set (the user's tunables
///   win) or QUADRA_NO_HUGE_PAGES is. Why: first touching fresh memory costs ~3.5 ms per MB in
///   4 KiB page faults on the VMs we measured, half of meshing 1e6 quads; glibc backs malloc
///   with transparent huge pages only through that tunable, read at start-up.
/// - OPENBLAS_THREAD_TIMEOUT=4 unless it is set. Why: OpenBLAS (linked for the solver's
///   CHOLMOD) starts its worker threads when it is loaded, and each spins with sched_yield for
///   2^28 cycles (its default timeout, 28) before sleeping: a whole core for the first 0.13 s of
///   every command, taken from the mesher's second thread (docs/architecture.md, "Start-up
///   environment", for the figures). With 4, the workers sleep at once and are woken when the
///   solver calls BLAS.
/// - QUADRA_STARTUP_ENV=1 (kStartupMarker) with either, so that the new image adds nothing even
///   if a loader dropped a variable (a setuid binary's GLIBC_TUNABLES).
/// Empty when kStartupMarker is set or the environment is already as wanted.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> startup_additions(
    const EnvLookup& env);

/// Sets startup_additions(getenv) and re-executes the program once (the new image finds the
/// marker set, so it does not re-execute again). Returns normally, with the environment as it
/// was, if there is nothing to set, if setenv or exec fails, or under a sanitizer.
void reexec_with_startup_environment(char** argv);

}  // namespace quadra::apps
