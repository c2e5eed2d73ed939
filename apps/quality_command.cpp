// quadra quality — placeholder until its issue lands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "apps/commands.hpp"

namespace quadra::apps {

void add_quality_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("quality", "not implemented yet");
  cmd->allow_extras();
  cmd->callback([&action] {
    action = [] {
      std::cerr << "quadra quality: not implemented yet\n";
      return 2;
    };
  });
}

}  // namespace quadra::apps
