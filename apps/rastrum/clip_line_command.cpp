// rastrum clip-line --algorithm A --window xmin,ymin,xmax,ymax x0,y0,x1,y1
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rastrum/geometry/clip_line.hpp"

namespace rastrum::cli {
namespace {

struct ClipLineArgs {
  std::string algorithm = "cohen-sutherland";
  std::string window;
  std::string segment;
};

int fail(const std::string& message) {
  std::fprintf(stderr, "rastrum clip-line: %s\n", message.c_str());
  return kExitInvalid;
}

// Exactly `count` comma-separated finite numbers, or nullopt.
std::optional<std::vector<double>> parse_numbers(const std::string& text, std::size_t count) {
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty() || item.find_first_of(" \t") != std::string::npos) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(item.c_str(), &end);
    if (end != item.c_str() + item.size() || !std::isfinite(v) || errno == ERANGE)
      return std::nullopt;
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) return std::nullopt;
  return out;
}

int run_clip_line(const ClipLineArgs& args) {
  const auto w = parse_numbers(args.window, 4);
  if (!w)
    return fail("--window '" + args.window +
                "' is not four finite numbers xmin,ymin,xmax,ymax separated by commas");
  const auto s = parse_numbers(args.segment, 4);
  if (!s)
    return fail("segment '" + args.segment +
                "' is not four finite numbers x0,y0,x1,y1 separated by commas");
  const geometry::Window window{(*w)[0], (*w)[1], (*w)[2], (*w)[3]};
  if (window.xmin > window.xmax || window.ymin > window.ymax)
    return fail("--window '" + args.window + "' has xmin > xmax or ymin > ymax");
  const geometry::Segment segment{{(*s)[0], (*s)[1]}, {(*s)[2], (*s)[3]}};
  auto result = args.algorithm == "liang-barsky"
                    ? geometry::clip_line_liang_barsky(segment, window)
                    : geometry::clip_line_cohen_sutherland(segment, window);
  if (!result) return fail(result.error().message);
  if (!result->has_value()) {
    std::printf("rejected\n");
  } else {
    const geometry::Segment& v = **result;
    std::printf("%.17g %.17g %.17g %.17g\n", v.a.x, v.a.y, v.b.x, v.b.y);
  }
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

}  // namespace

Command add_clip_line_command(CLI::App& program) {
  auto args = std::make_shared<ClipLineArgs>();
  CLI::App* app = program.add_subcommand(
      "clip-line",
      "Clip a line segment to a rectangular window (Cohen-Sutherland or Liang-Barsky)");
  app->add_option("--algorithm", args->algorithm,
                  "cohen-sutherland (default: outcodes, repeated splitting) or liang-barsky "
                  "(parametric, entering and leaving)")
      ->check(CLI::IsMember({"cohen-sutherland", "liang-barsky"}))
      ->type_name("A");
  app->add_option("--window", args->window, "The window, a closed rectangle")
      ->required()
      ->type_name("xmin,ymin,xmax,ymax")
      ->allow_extra_args(false);
  app->add_option("SEGMENT", args->segment, "The segment from (x0, y0) to (x1, y1)")
      ->required()
      ->type_name("x0,y0,x1,y1");
  app->footer(
      "Prints the visible part as 'x0 y0 x1 y1' (%.17g), in the segment's direction, or\n"
      "'rejected'. A segment that only touches the window prints that point twice; a\n"
      "point segment is visible when it lies in the window or on its boundary. Coordinates\n"
      "that are NaN or infinite, and windows with xmin > xmax or ymin > ymax, are errors.\n"
      "A value that starts with '-' may follow '=' (--window=-1,-1,1,1) or '--'.\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error).");
  return {app, [args] { return run_clip_line(*args); }};
}

}  // namespace rastrum::cli
