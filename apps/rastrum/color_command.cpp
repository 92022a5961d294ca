// rastrum color SUBCOMMAND: colour-model tools. `convert` reads colours from standard input
// and writes them in another model; `spectrum` integrates a spectrum to XYZ and reports its
// chromaticity, dominant wavelength and purity; `diagram` draws the CIE 1931 chromaticity
// diagram.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "commands.hpp"
#include "rastrum/color/cie.hpp"
#include "rastrum/color/models.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/plot/chromaticity_diagram.hpp"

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

// ---- spectrum ----

// Largest accepted spectrum, in rows (a 1 nm table has 471).
constexpr std::size_t kMaxSpectrumRows = 100000;

struct SpectrumArgs {
  std::string file;
  std::string scale = "relative";
  std::string white;
};

int fail_spectrum(const std::string& message) {
  std::fprintf(stderr, "rastrum color spectrum: %s\n", message.c_str());
  return kExitInvalid;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// One finite number filling the whole field.
bool parse_number(const std::string& field, double& out) {
  const std::string f = trim(field);
  if (f.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(f.c_str(), &end);
  return end == f.c_str() + f.size() && std::isfinite(out) && errno != ERANGE;
}

// "x,y" as a point.
bool parse_point(const std::string& text, Point2d& out) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) return false;
  return parse_number(text.substr(0, comma), out.x) && parse_number(text.substr(comma + 1), out.y);
}

int run_spectrum(const SpectrumArgs& args) {
  Point2d white = color::kD65White;
  if (!args.white.empty() && !parse_point(args.white, white))
    return fail_spectrum("--white '" + args.white + "' is not two numbers x,y");
  std::ifstream file;
  if (args.file != "-") {
    file.open(args.file, std::ios::binary);
    if (!file) return fail_spectrum("cannot open '" + args.file + "'");
  }
  std::istream& in = args.file == "-" ? std::cin : file;
  const std::string name = args.file == "-" ? "<stdin>" : args.file;
  std::vector<color::SpectralSample> samples;
  std::string line;
  bool header_allowed = true;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (line.size() > kMaxLineLength)
      return fail_spectrum(where + "longer than " + std::to_string(kMaxLineLength) + " characters");
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const bool is_header = header_allowed && std::isalpha(static_cast<unsigned char>(text[0]));
    header_allowed = false;
    if (is_header) continue;
    const auto comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
      return fail_spectrum(where + "expected 'wavelength_nm,value', got '" + text + "'");
    color::SpectralSample s;
    if (!parse_number(text.substr(0, comma), s.wavelength_nm))
      return fail_spectrum(where + "wavelength '" + trim(text.substr(0, comma)) +
                           "' is not a finite number");
    if (!parse_number(text.substr(comma + 1), s.value))
      return fail_spectrum(where + "value '" + trim(text.substr(comma + 1)) +
                           "' is not a finite number");
    if (!samples.empty() && !(s.wavelength_nm > samples.back().wavelength_nm))
      return fail_spectrum(where + "wavelength " + trim(text.substr(0, comma)) +
                           " nm does not increase");
    if (samples.size() == kMaxSpectrumRows)
      return fail_spectrum(where + "more than " + std::to_string(kMaxSpectrumRows) + " rows");
    samples.push_back(s);
  }
  if (in.bad()) return fail_spectrum("cannot read '" + args.file + "'");
  if (samples.empty()) return fail_spectrum(name + ": no 'wavelength_nm,value' rows");

  color::SpectrumOptions options;
  options.scale = args.scale == "absolute" ? color::SpectrumScale::absolute
                  : args.scale == "raw"    ? color::SpectrumScale::raw
                                           : color::SpectrumScale::unit_luminance;
  auto xyz = color::spectrum_to_xyz(samples, options);
  if (!xyz) return fail_spectrum(name + ": " + xyz.error().message);
  auto xy = color::xyz_to_xy(*xyz);
  if (!xy) return fail_spectrum(name + ": " + xy.error().message);
  std::printf("X %.9g\nY %.9g\nZ %.9g\nx %.9g\ny %.9g\n", (*xyz)[0], (*xyz)[1], (*xyz)[2], xy->x,
              xy->y);
  if (*xy == white) {
    std::printf("dominant_wavelength_nm none\npurity 0\n");
  } else {
    auto d = color::dominant_wavelength(*xy, white);
    if (!d) return fail_spectrum(d.error().message);
    std::printf("%s %.9g\npurity %.9g\n",
                d->complementary ? "complementary_wavelength_nm" : "dominant_wavelength_nm",
                d->wavelength_nm, d->purity);
  }
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
}

void add_spectrum(CLI::App& color_app, std::vector<Command>& subcommands) {
  auto args = std::make_shared<SpectrumArgs>();
  CLI::App* app = color_app.add_subcommand(
      "spectrum", "XYZ, chromaticity, dominant wavelength and purity of a spectrum");
  app->add_option("FILE", args->file, "CSV of 'wavelength_nm,value' rows ('-': standard input)")
      ->required();
  app->add_option("--scale", args->scale,
                  "relative (Y = 1, the default), absolute (k = 683 lm/W) or raw (k = 1)")
      ->check(CLI::IsMember({"relative", "absolute", "raw"}))
      ->type_name("S");
  app->add_option("--white", args->white,
                  "White point x,y for the dominant wavelength "
                  "(default D65, 0.3127,0.3290)")
      ->type_name("X,Y");
  app->footer(
      "FILE: one 'wavelength_nm,value' row per line, wavelengths strictly increasing, any\n"
      "spacing. Blank lines and lines starting with '#' are skipped, and so is a first row\n"
      "starting with a letter (a header). One row alone is a spectral line.\n\n"
      "The spectrum is interpolated linearly onto the 1 nm grid 360..830 nm (zero outside\n"
      "its range) and summed against the CIE 1931 2 degree colour-matching functions.\n\n"
      "Output, one 'name value' per line (%.9g): X, Y, Z, x, y, then\n"
      "dominant_wavelength_nm (or complementary_wavelength_nm for purples, whose ray from\n"
      "the white meets the line of purples; 'none' for the white itself) and purity\n"
      "(excitation purity; above 1 outside the spectral locus).\n\n"
      "Exit status: 0 success; 2 invalid input or usage (one line on standard error,\n"
      "naming the file and line).");
  subcommands.push_back({app, [args] { return run_spectrum(*args); }});
}

// ---- diagram ----

constexpr const char* kDiagramOutput = "chromaticity.png";

struct DiagramArgs {
  std::string output;
  std::vector<std::string> gamuts;
  std::string size = "800x900";
};

int fail_diagram(const std::string& message, int status = kExitInvalid) {
  std::fprintf(stderr, "rastrum color diagram: %s\n", message.c_str());
  return status;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream stream(text);
  while (std::getline(stream, part, by))
    parts.push_back(trim(part));
  if (!text.empty() && text.back() == by) parts.emplace_back();
  return parts;
}

// Gamut names separated by commas; "custom:x1,y1,x2,y2,x3,y3" takes the next five fields
// as well (red, green, blue; D65 white).
Result<std::vector<color::Gamut>> parse_gamuts(const std::vector<std::string>& values) {
  std::vector<color::Gamut> gamuts;
  std::vector<std::string> fields;
  for (const std::string& v : values)
    for (std::string& f : split(v, ','))
      fields.push_back(std::move(f));
  constexpr std::string_view kCustom = "custom:";
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const std::string& f = fields[k];
    if (f.rfind(kCustom, 0) == 0) {
      if (k + 5 >= fields.size())
        return make_error("--gamut custom: needs six numbers x1,y1,x2,y2,x3,y3");
      double c[6];
      fields[k] = f.substr(kCustom.size());
      for (int n = 0; n < 6; ++n)
        if (!parse_number(fields[k + std::size_t(n)], c[n]))
          return make_error("--gamut custom: '" + fields[k + std::size_t(n)] +
                            "' is not a finite number");
      auto g = color::make_gamut("custom", {c[0], c[1]}, {c[2], c[3]}, {c[4], c[5]});
      if (!g) return make_error("--gamut custom: " + g.error().message);
      gamuts.push_back(*g);
      k += 5;
      continue;
    }
    auto named = color::find_gamut(f);
    if (!named)
      return make_error("--gamut: unknown gamut '" + f +
                        "' (srgb, adobe-rgb, rec2020, custom:x1,y1,x2,y2,x3,y3)");
    gamuts.push_back(*named);
  }
  return gamuts;
}

int run_diagram(const DiagramArgs& args) {
  auto gamuts = parse_gamuts(args.gamuts);
  if (!gamuts) return fail_diagram(gamuts.error().message);
  plot::DiagramOptions options;
  options.gamuts = *gamuts;
  const auto x = args.size.find('x');
  double w = 0, h = 0;
  if (x == std::string::npos || !parse_number(args.size.substr(0, x), w) ||
      !parse_number(args.size.substr(x + 1), h) || w != std::floor(w) || h != std::floor(h) ||
      w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    return fail_diagram("--size '" + args.size + "' is not WIDTHxHEIGHT in pixels, 1.." +
                        std::to_string(kMaxImageSide));
  options.width = static_cast<int>(w);
  options.height = static_cast<int>(h);
  const std::string output = args.output.empty() ? kDiagramOutput : args.output;
  if (output == "-" && ::isatty(STDOUT_FILENO) == 1)
    return fail_diagram(
        "refusing to write PNG data to a terminal; redirect the output or use -o "
        "FILE");
  auto image = plot::chromaticity_diagram(options);
  if (!image) return fail_diagram(image.error().message);
  auto png = io::encode_png(*image);
  if (!png) return fail_diagram(png.error().message, kExitFailure);
  if (auto written = io::write_file_atomic(output, *png); !written)
    return fail_diagram(written.message(), kExitFailure);
  return kExitOk;
}

void add_diagram(CLI::App& color_app, std::vector<Command>& subcommands) {
  auto args = std::make_shared<DiagramArgs>();
  CLI::App* app = color_app.add_subcommand("diagram", "Draw the CIE 1931 chromaticity diagram");
  app->add_option("-o,--output", args->output,
                  std::string("Output PNG, '-' for standard output. Default: ") + kDiagramOutput)
      ->type_name("OUT.png");
  app->add_option("--gamut", args->gamuts,
                  "Gamut triangles to draw, comma-separated: srgb, adobe-rgb, rec2020, "
                  "custom:x1,y1,x2,y2,x3,y3")
      ->type_name("NAME,...");
  app->add_option("--size", args->size, "Picture size in pixels (default 800x900)")
      ->type_name("WxH");
  app->footer(
      "The horseshoe is the spectral locus (360..699 nm; longer wavelengths have the same\n"
      "chromaticity) closed by the line of purples, each point filled with its colour at\n"
      "the brightest displayable luminance (linear sRGB, negatives clipped). Grid lines\n"
      "every 0.1 from 0 to 0.8 (x) and 0.9 (y), brighter axes; ticks outward along the\n"
      "locus every 10 nm from 380 to 700 nm, longer at 400, 450, ..., 700 nm. Gamut\n"
      "triangles in order: black, white, magenta, blue, orange, green; the D65 white is a\n"
      "ringed dot.\n\n"
      "Exit status: 0 success; 2 invalid usage; 1 the output cannot be written (an existing\n"
      "file is then kept).");
  subcommands.push_back({app, [args] { return run_diagram(*args); }});
}

}  // namespace

Command add_color_command(CLI::App& program) {
  CLI::App* app = program.add_subcommand("color", "Colour models, conversions and perception");
  app->require_subcommand(1);
  auto subcommands = std::make_shared<std::vector<Command>>();
  add_convert(*app, *subcommands);
  add_spectrum(*app, *subcommands);
  add_diagram(*app, *subcommands);
  return {app, [subcommands] {
            for (const Command& sub : *subcommands)
              if (sub.app->parsed()) return sub.run();
            return kExitInvalid;
          }};
}

}  // namespace rastrum::cli
