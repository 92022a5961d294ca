// rastrum clip --algorithm A --subject WKT --window WKT
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>

#include "commands.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/wkt.hpp"

namespace rastrum::cli {
namespace {

struct ClipArgs {
  std::string algorithm = "sutherland-hodgman";
  std::string subject;
  std::string window;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "%s\n", message.c_str());
  return kExitInvalid;
}

// The WKT itself, '@FILE' for a file's contents, '-' for standard input.
bool read_argument(const std::string& value, std::string& text, std::string& problem) {
  if (value == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return true;
  }
  if (!value.empty() && value[0] == '@') {
    std::ifstream in(value.substr(1), std::ios::binary);
    if (!in) {
      problem = "cannot read " + value.substr(1);
      return false;
    }
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
  }
  text = value;
  return true;
}

int run_clip(const ClipArgs& args) {
  if (args.subject == "-" && args.window == "-")
    return fail("rastrum: clip: only one of --subject and --window can read standard input");
  geometry::MultiPolygon subject, window;
  for (auto [name, value, target] : {std::tuple{"--subject", &args.subject, &subject},
                                     std::tuple{"--window", &args.window, &window}}) {
    std::string text, problem;
    if (!read_argument(*value, text, problem)) return fail(std::string(name) + ": " + problem);
    auto parsed = geometry::parse_wkt(text);
    if (!parsed) return fail(std::string(name) + ": " + parsed.error().message);
    *target = std::move(*parsed);
  }

  Result<geometry::MultiPolygon> clipped = geometry::MultiPolygon{};
  if (args.algorithm == "sutherland-hodgman") {
    if (window.size() != 1 || !window[0].holes.empty())
      return fail(
          "--window: Sutherland-Hodgman needs one convex polygon without holes (use "
          "--algorithm weiler-atherton for others)");
    clipped = geometry::clip_sutherland_hodgman(subject, window[0].shell);
  } else {
    clipped = geometry::clip_weiler_atherton(subject, window);
  }
  if (!clipped) {
    // The clippers name the input at fault as "window: ..." or "subject: ...".
    const std::string& message = clipped.error().message;
    if (message.rfind("window: ", 0) == 0 || message.rfind("subject: ", 0) == 0)
      return fail("--" + message);
    return fail("rastrum: clip: " + message);
  }
  const std::string out = geometry::to_wkt(*clipped) + "\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

}  // namespace

Command add_clip_command(CLI::App& program) {
  auto args = std::make_shared<ClipArgs>();
  CLI::App* app = program.add_subcommand("clip", "Clip a polygon by a window (both in WKT)");
  app->add_option("--algorithm", args->algorithm,
                  "sutherland-hodgman (default; convex window) or weiler-atherton (any simple "
                  "window; the subject may be concave and have holes)")
      ->check(CLI::IsMember({"sutherland-hodgman", "weiler-atherton"}))
      ->type_name("A");
  app->add_option("--subject", args->subject,
                  "POLYGON or MULTIPOLYGON to clip: the WKT, @FILE, or - for standard input")
      ->required()
      ->type_name("WKT");
  app->add_option("--window", args->window,
                  "POLYGON (or MULTIPOLYGON) to clip by: the WKT, @FILE, or - for standard input")
      ->required()
      ->type_name("WKT");
  app->footer(
      "Prints the intersection as one WKT geometry (POLYGON EMPTY, POLYGON or MULTIPOLYGON),\n"
      "coordinates in %.17g. Sutherland-Hodgman keeps each subject polygon as one ring,\n"
      "with zero-width edges along the window where a concave subject is cut apart.\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error naming\n"
      "the option at fault).");
  return {app, [args] { return run_clip(*args); }};
}

}  // namespace rastrum::cli
