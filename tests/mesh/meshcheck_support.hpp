#pragma once
// Test support: run the independent checker tests/tools/meshcheck.py on a written mesh, and
// write the .poly.txt it reads.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/point.hpp"

namespace quadra::test {

/// Runs meshcheck on msh against poly (extra: more options, e.g. "--size 0.01"); fills *report
/// with its --json output when given. Returns its exit status (0 valid, 1 invalid,
/// 2 unreadable), -1 if it did not exit normally.
inline int run_meshcheck(const std::filesystem::path& msh, const std::filesystem::path& poly,
                         nlohmann::json* report = nullptr, const std::string& extra = "") {
  const std::filesystem::path out = msh.string() + ".json";
  const std::string cmd = std::string(QUADRA_PYTHON3) + " " + QUADRA_MESHCHECK + " '" +
                          msh.string() + "' '" + poly.string() + "' " + extra + " --json '" +
                          out.string() + "' > '" + msh.string() + ".log' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(out);
  if (in && report) *report = nlohmann::json::parse(in);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// Writes rings (outer first, then holes) as a .poly.txt file, doubles round-trip exact.
inline void write_poly_txt(const std::filesystem::path& path,
                           const std::vector<std::vector<geometry::Point2>>& rings) {
  std::ofstream out(path);
  out.precision(17);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    if (r) out << "hole\n";
    for (const geometry::Point2& p : rings[r]) out << p.x << " " << p.y << "\n";
  }
}

}  // namespace quadra::test
