// The rastrum program: parses the command line and runs one subcommand. Only this program
// prints and chooses exit statuses; the library returns errors as values.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"

namespace {

// CLI11 messages are one line already; make sure of it, since the contract is one line.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rastrum::cli;
  CLI::App program{"rastrum: exact raster graphics from first principles.", "rastrum"};
  program.set_version_flag("--version", RASTRUM_VERSION);
  program.require_subcommand(1);
  program.footer("Run 'rastrum COMMAND --help' for the options of a command.");

  std::vector<Command> commands;
  commands.push_back(add_render_command(program));
  commands.push_back(add_clip_command(program));
  commands.push_back(add_clip_line_command(program));
  commands.push_back(add_color_command(program));
  commands.push_back(add_dither_command(program));
  commands.push_back(add_ifs_command(program));
  commands.push_back(add_run_gl_command(program));

  try {
    program.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0: CLI11 prints them.
    if (e.get_exit_code() == 0) return program.exit(e);
    std::fprintf(stderr, "rastrum: %s (run 'rastrum --help' for usage)\n",
                 one_line(e.what()).c_str());
    return kExitInvalid;
  }
  try {
    for (const Command& command : commands)
      if (command.app->parsed()) return command.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rastrum: %s\n", one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitInvalid;
}
