// quadra: direct all-quad meshing of polygons and heat conduction on the meshes.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string_view>

#include "apps/commands.hpp"
#include "apps/heap_counter.hpp"
#include "apps/startup_environment.hpp"
#include "geometry/input_error.hpp"

int main(int argc, char** argv) {
  quadra::apps::reexec_with_startup_environment(argv);
  if (argc > 1 && std::string_view(argv[1]) == "bench") quadra::apps::heap_counting_start();
  CLI::App app{"quadra: direct all-quadrilateral meshing of 2D polygons and heat conduction"};
  app.require_subcommand(1);
  quadra::apps::Action action;
  quadra::apps::add_bench_command(app, action);
  quadra::apps::add_check_command(app, action);
  quadra::apps::add_contour_command(app, action);
  quadra::apps::add_mesh_command(app, action);
  quadra::apps::add_quality_command(app, action);
  quadra::apps::add_solve_command(app, action);
  quadra::apps::add_sweep_command(app, action);
  quadra::apps::add_serve_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and succeeds; every other parse error is a usage error: exit 2.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 0;
  } catch (const quadra::geometry::InputError& e) {
    std::cerr << "quadra: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "quadra: internal error: " << e.what() << "\n";
    return 3;
  }
}
