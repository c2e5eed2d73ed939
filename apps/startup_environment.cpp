#include "apps/startup_environment.hpp"

#include <unistd.h>

#include <cstdlib>

namespace quadra::apps {

std::vector<std::pair<std::string, std::string>> startup_additions(const EnvLookup& env) {
  std::vector<std::pair<std::string, std::string>> out;
  if (env(kStartupMarker) != nullptr) return out;  // re-executed already, or asked not to
  if (env("GLIBC_TUNABLES") == nullptr && env("QUADRA_NO_HUGE_PAGES") == nullptr)
    out.emplace_back("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1");
  if (env("OPENBLAS_THREAD_TIMEOUT") == nullptr) out.emplace_back("OPENBLAS_THREAD_TIMEOUT", "4");
  if (!out.empty()) out.emplace_back(kStartupMarker, "1");
  return out;
}

void reexec_with_startup_environment(char** argv) {
#if defined(__SANITIZE_ADDRESS__)
  (void)argv;  // the sanitizer's allocator ignores glibc's tunables; speed is not its point
#else
  const auto additions = startup_additions([](const char* name) { return std::getenv(name); });
  if (additions.empty()) return;
  auto unset_all = [&] {
    for (const auto& [name, value] : additions) unsetenv(name.c_str());
  };
  for (const auto& [name, value] : additions) {
    if (setenv(name.c_str(), value.c_str(), 1) != 0) {
      unset_all();  // carry on as started, not half set
      return;
    }
  }
  execv("/proc/self/exe", argv);
  unset_all();  // exec failed: carry on as started
#endif
}

}  // namespace quadra::apps
