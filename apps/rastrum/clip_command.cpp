// rastrum clip (placeholder until the command lands)
#include <memory>

#include "commands.hpp"

namespace rastrum::cli {

Command add_clip_command(CLI::App& program) {
  CLI::App* app = program.add_subcommand("clip", "(in progress)");
  return {app, [] { return kExitFailure; }};
}

}  // namespace rastrum::cli
