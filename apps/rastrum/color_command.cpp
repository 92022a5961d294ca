// rastrum color SUBCOMMAND: colour-model tools. `convert` reads colours from standard input
// and writes them in another model; further subcommands register next to it.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rastrum/color/models.hpp"

namespace rastrum::cli {
namespace {

// Longest accepted input line; longer ones are errors rather than unbounded buffers.
constexpr std::size_t kMaxLineLength = 4096;
// Magnitudes below this are written as 0: the hub's round-off is about 1e-16.
constexpr double kZeroBelow = 1e-12;

struct ConvertArgs {
  std::string from;
  std::string to;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "rastrum color convert: %s\n", message.c_str());
  return kExitInvalid;
}

std::vector<std::string> model_names() {
  std::vector<std::string> names;
  for (color::Model m : color::kAllModels)
    names.emplace_back(color::model_name(m));
  return names;
}

// Whitespace-separated finite numbers; false on anything else.
bool parse_line(const std::string& line, std::vector<double>& out) {
  out.clear();
  std::istringstream words(line);
  std::string word;
  while (words >> word) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(v) || errno == ERANGE) return false;
    out.push_back(v);
  }
  return true;
}

int run_convert(const ConvertArgs& args) {
  const color::Model from = *color::parse_model(args.from);
  const color::Model to = *color::parse_model(args.to);
  const auto expected = static_cast<std::size_t>(color::channel_count(from));
  std::string line;
  std::vector<double> numbers;
  for (std::size_t number = 1; std::getline(std::cin, line); ++number) {
    const std::string where = "line " + std::to_string(number) + ": ";
    if (line.size() > kMaxLineLength)
      return fail(where + "longer than " + std::to_string(kMaxLineLength) + " characters");
    if (!parse_line(line, numbers))
      return fail(where + "'" + line + "' is not a list of finite numbers");
    if (numbers.empty()) continue;
    if (numbers.size() != expected)
      return fail(where + "expected " + std::to_string(expected) + " numbers for " + args.from +
                  ", got " + std::to_string(numbers.size()));
    color::Channels in{};
    for (std::size_t i = 0; i < expected; ++i)
      in[i] = numbers[i];
    auto out = color::convert(from, to, in);
    if (!out) return fail(where + out.error().message);
    for (int i = 0; i < color::channel_count(to); ++i) {
      // Round-off of the trip through the hub (and -0) prints as 0.
      const double v = std::fabs((*out)[i]) < kZeroBelow ? 0.0 : (*out)[i];
      std::printf(i == 0 ? "%.9g" : " %.9g", v);
    }
    std::printf("\n");
  }
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

void add_convert(CLI::App& color_app, std::vector<Command>& subcommands) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* app = color_app.add_subcommand(
      "convert", "Convert colours read from standard input between colour models");
  const std::vector<std::string> names = model_names();
  app->add_option("--from", args->from, "Model of the input lines")
      ->required()
      ->check(CLI::IsMember(names))
      ->type_name("S");
  app->add_option("--to", args->to, "Model of the output lines")
      ->required()
      ->check(CLI::IsMember(names))
      ->type_name("S");
  app->footer(
      "Models: srgb (0..1, encoded with the IEC 61966-2-1 curve), linear-rgb, xyz (D65,\n"
      "white Y = 1), xyy, lab, luv (D65), hsv, hsl (hue in degrees), cmy, cmyk (4 numbers),\n"
      "yiq (NTSC), yuv (BT.601 analog). HSV to YUV act on encoded sRGB; every conversion\n"
      "goes through linear RGB. Values outside 0..1 are allowed (extended range).\n\n"
      "Each input line holds the numbers of one colour separated by blanks; blank lines\n"
      "are skipped. Each output line holds the converted colour (%.9g; magnitudes below\n"
      "1e-12 are written as 0). On a bad line, the lines before it have been written and\n"
      "the command stops.\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error,\n"
      "naming the line number).");
  subcommands.push_back({app, [args] { return run_convert(*args); }});
}

}  // namespace

Command add_color_command(CLI::App& program) {
  CLI::App* app = program.add_subcommand("color", "Colour models, conversions and perception");
  app->require_subcommand(1);
  auto subcommands = std::make_shared<std::vector<Command>>();
  add_convert(*app, *subcommands);
  return {app, [subcommands] {
            for (const Command& sub : *subcommands)
              if (sub.app->parsed()) return sub.run();
            return kExitInvalid;
          }};
}

}  // namespace rastrum::cli
