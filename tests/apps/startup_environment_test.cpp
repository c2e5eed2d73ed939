// apps/startup_environment.cpp: which variables quadra sets before re-executing itself.
#include "apps/startup_environment.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using quadra::apps::startup_additions;
using Additions = std::vector<std::pair<std::string, std::string>>;

/// startup_additions in an environment holding exactly `vars`.
Additions additions_in(const std::map<std::string, std::string>& vars) {
  return startup_additions([&](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  });
}

const std::pair<std::string, std::string> kHugePages{"GLIBC_TUNABLES", "glibc.malloc.hugetlb=1"};
const std::pair<std::string, std::string> kBlasSleeps{"OPENBLAS_THREAD_TIMEOUT", "4"};
const std::pair<std::string, std::string> kMarker{"QUADRA_STARTUP_ENV", "1"};

TEST(StartupEnvironment, AFreshEnvironmentGetsHugePagesAndSleepingBlasThreads) {
  EXPECT_EQ(additions_in({}), (Additions{kHugePages, kBlasSleeps, kMarker}));
}

TEST(StartupEnvironment, TheUsersSettingsWin) {
  EXPECT_EQ(additions_in({{"GLIBC_TUNABLES", "glibc.malloc.arena_max=1"}}),
            (Additions{kBlasSleeps, kMarker}));
  EXPECT_EQ(additions_in({{"QUADRA_NO_HUGE_PAGES", "1"}}), (Additions{kBlasSleeps, kMarker}));
  EXPECT_EQ(additions_in({{"OPENBLAS_THREAD_TIMEOUT", "28"}}), (Additions{kHugePages, kMarker}));
  EXPECT_TRUE(additions_in({{"GLIBC_TUNABLES", "x"}, {"OPENBLAS_THREAD_TIMEOUT", "28"}}).empty());
}

TEST(StartupEnvironment, NothingToSetAfterTheReExecution) {
  // What the re-executed image sees: both set, so it does not re-execute again.
  EXPECT_TRUE(
      additions_in({{"GLIBC_TUNABLES", "glibc.malloc.hugetlb=1"}, {"OPENBLAS_THREAD_TIMEOUT", "4"}})
          .empty());
  EXPECT_TRUE(
      additions_in({{"QUADRA_NO_HUGE_PAGES", "1"}, {"OPENBLAS_THREAD_TIMEOUT", "4"}}).empty());
}

}  // namespace
