// quadra mesh — placeholder until its issue lands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "apps/commands.hpp"

namespace quadra::apps {

void add_mesh_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("mesh", "not implemented yet");
  cmd->allow_extras();
  cmd->callback([&action] {
    action = [] {
      std::cerr << "quadra mesh: not implemented yet\n";
      return 2;
    };
  });
}

}  // namespace quadra::apps
