// Each subcommand lives in its own file and registers itself on the program's CLI11 app.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace rastrum::cli {

// Exit statuses of the command-line contract.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalid = 2;

struct Command {
  CLI::App* app;
  // Runs the command after a successful parse; returns the exit status.
  std::function<int()> run;
};

Command add_render_command(CLI::App& program);
Command add_clip_command(CLI::App& program);
Command add_clip_line_command(CLI::App& program);
Command add_color_command(CLI::App& program);
Command add_dither_command(CLI::App& program);
Command add_ifs_command(CLI::App& program);
Command add_run_gl_command(CLI::App& program);

}  // namespace rastrum::cli
