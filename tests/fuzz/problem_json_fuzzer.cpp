// libFuzzer target: the heat-problem reader as `quadra solve` calls it (read_problem on a file:
// JSON syntax with FILE:LINE:COLUMN, then every key and value, the polygon and the edge
// references) on arbitrary bytes. The bytes are written to input.problem.json in a private
// directory whose other entries link to the files of data/, so the seeds' relative
// "floorplan.poly.txt" resolves as it does beside data/'s own problem files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fem/problem_reader.hpp"
#include "geometry/input_error.hpp"

namespace {

namespace fs = std::filesystem;

/// The private directory, made once per process and removed at exit.
const fs::path& input_file() {
  static const fs::path file = [] {
    const fs::path dir =
        fs::temp_directory_path() / ("quadra-fuzz-problem-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    for (const auto& entry : fs::directory_iterator(QUADRA_FUZZ_DATA_DIR)) {
      const fs::path link = dir / entry.path().filename();
      if (!fs::exists(fs::symlink_status(link))) fs::create_symlink(entry.path(), link);
    }
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(
          fs::temp_directory_path() / ("quadra-fuzz-problem-" + std::to_string(::getpid())),
          ignored);
    });
    return dir / "input.problem.json";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_file(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)quadra::fem::read_problem(input_file());
  } catch (const quadra::geometry::InputError&) {
    // The expected refusal; any other exception escapes and is a finding.
  }
  return 0;
}
