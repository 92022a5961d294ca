// The scene loader: JSON text to a validated Scene, with one error message that names the
// place of the first problem found.
//
// Checks run in a fixed order so that the reported error does not depend on the JSON
// library's key order: within an object, unknown keys first, then the known keys in the
// order the format lists them. Nothing here recurses on the input's nesting (the JSON
// library's parser and destructor are iterative too), so deeply nested input is safe.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rastrum/color/cie.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/geometry/transform2d.hpp"
#include "rastrum/scene/scene.hpp"
#include "scene/parse_p.hpp"
#include "scene/scene3d_p.hpp"
#include "scene/suggest_p.hpp"

namespace rastrum::scene {
// The readers of single values, shared with the 3D part of the loader (parse3d.cpp).
namespace parse_detail {

using json = nlohmann::json;
using Keys = std::initializer_list<std::string_view>;

std::string quote(std::string_view s) {
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

// A short rendering of a JSON value for "got ..." in messages: scalars as written, arrays
// and objects abbreviated (at most two levels and a few elements, so the text stays short
// however large or deep the value is).
void describe_into(const json& v, int depth, std::string& out) {
  constexpr std::size_t kMaxItems = 4;
  constexpr std::size_t kMaxString = 40;
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    std::string text = quote(s.size() > kMaxString ? s.substr(0, kMaxString) : s);
    if (s.size() > kMaxString) text.insert(text.size() - 1, "...");
    out += text;
  } else if (v.is_number_float() && !std::isfinite(v.get<double>())) {
    out += "a non-finite number";
  } else if (v.is_array() || v.is_object()) {
    const bool array = v.is_array();
    if (v.empty()) {
      out += array ? "[]" : "{}";
      return;
    }
    if (depth >= 2) {
      out += array ? "[...]" : "{...}";
      return;
    }
    out += array ? '[' : '{';
    std::size_t n = 0;
    for (auto it = v.begin(); it != v.end(); ++it, ++n) {
      if (n > 0) out += ", ";
      if (n == kMaxItems) {
        out += "...";
        break;
      }
      if (!array) out += quote(it.key()) + ": ";
      describe_into(*it, depth + 1, out);
    }
    out += array ? ']' : '}';
  } else {
    out += v.dump();
  }
}

std::string describe(const json& v) {
  std::string out;
  describe_into(v, 0, out);
  return out;
}

// A key that is not a plain name (keys of unknown members can hold anything, newlines
// included) is written as ["..."] with JSON escapes, so a message stays one line.
std::string join(std::string_view path, std::string_view key) {
  const bool plain = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!plain) return std::string(path) + "[" + quote(key) + "]";
  if (path.empty()) return std::string(key);
  return std::string(path) + "." + std::string(key);
}
std::string index(std::string_view path, std::size_t i) {
  return std::string(path) + "[" + std::to_string(i) + "]";
}

Error fail(std::string_view path, std::string_view message) {
  if (path.empty()) return make_error(std::string(message));
  return make_error(std::string(path) + ": " + std::string(message));
}
Error expected(std::string_view path, std::string_view what, const json& got) {
  return fail(path, "expected " + std::string(what) + ", got " + describe(got));
}

// "a", "b", or "c" (or with an empty conjunction: "a", "b", "c").
std::string list_names(Keys names, std::string_view conjunction = "or") {
  std::string out;
  std::size_t n = 0;
  for (std::string_view name : names) {
    if (n > 0 && n + 1 == names.size() && !conjunction.empty())
      out += (names.size() == 2 ? " " : ", ") + std::string(conjunction) + " ";
    else if (n > 0)
      out += ", ";
    out += quote(name);
    ++n;
  }
  return out;
}

// Unknown keys are errors: a misspelt optional key would otherwise be silently ignored.
Status check_keys(const json& object, std::string_view path, Keys allowed, std::string_view owner) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    bool known = false;
    for (std::string_view a : allowed)
      known = known || a == key;
    if (known) continue;
    std::string message = "unknown key " + quote(key);
    if (auto hint = detail::closest_match(key, allowed))
      message += " (did you mean " + quote(*hint) + "?)";
    else
      message += " (keys of " + std::string(owner) + ": " + list_names(allowed, "") + ")";
    return fail(path, message);
  }
  return {};
}

const json* find(const json& object, std::string_view key) {
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

Result<const json*> require(const json& object, std::string_view path, std::string_view key) {
  if (const json* v = find(object, key)) return v;
  return fail(path, "missing key " + quote(key));
}

// An integer in [lo, hi]. Numbers written with a fraction or exponent are accepted when
// their value is a whole number (3.0, 1e3), as JSON does not tell them apart.
Result<std::int64_t> get_integer(const json& v, std::string_view path, std::int64_t lo,
                                 std::int64_t hi) {
  auto out_of_range = [&] {
    return fail(path, describe(v) + " is out of range (" + std::to_string(lo) + ".." +
                          std::to_string(hi) + ")");
  };
  std::int64_t value = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > std::uint64_t(hi)) return out_of_range();
    value = std::int64_t(u);
  } else if (v.is_number_integer()) {
    value = v.get<std::int64_t>();
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d)) return expected(path, "a finite number", v);
    if (std::floor(d) != d) return expected(path, "an integer", v);
    // Compare as doubles first: converting an out-of-range double to int64 is undefined.
    if (d < double(lo) || d > double(hi)) return out_of_range();
    value = std::int64_t(d);
  } else {
    return expected(path, "an integer", v);
  }
  if (value < lo || value > hi) return out_of_range();
  return value;
}

Result<double> get_finite(const json& v, std::string_view path) {
  if (!v.is_number()) return expected(path, "a number", v);
  const double d = v.get<double>();
  if (!std::isfinite(d)) return expected(path, "a finite number", v);
  return d;
}

Result<bool> get_bool(const json& v, std::string_view path) {
  if (!v.is_boolean()) return expected(path, "true or false", v);
  return v.get<bool>();
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

constexpr std::string_view kColorForms =
    "a colour \"#rrggbb\", \"#rrggbbaa\", [r, g, b] or [r, g, b, a]";

Result<Rgba8> get_color(const json& v, std::string_view path) {
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if ((s.size() == 7 || s.size() == 9) && s[0] == '#') {
      std::uint8_t channels[4] = {0, 0, 0, 255};
      bool ok = true;
      for (std::size_t c = 0; c * 2 + 1 < s.size(); ++c) {
        const int hi = hex_digit(s[1 + 2 * c]), lo = hex_digit(s[2 + 2 * c]);
        ok = ok && hi >= 0 && lo >= 0;
        if (ok) channels[c] = std::uint8_t(hi * 16 + lo);
      }
      if (ok) return Rgba8{channels[0], channels[1], channels[2], channels[3]};
    }
    return expected(path, kColorForms, v);
  }
  if (v.is_array() && (v.size() == 3 || v.size() == 4)) {
    std::uint8_t channels[4] = {0, 0, 0, 255};
    for (std::size_t c = 0; c < v.size(); ++c) {
      auto value = get_integer(v[c], index(path, c), 0, 255);
      if (!value) return value.error();
      channels[c] = std::uint8_t(*value);
    }
    return Rgba8{channels[0], channels[1], channels[2], channels[3]};
  }
  return expected(path, kColorForms, v);
}

Result<Point2i> get_integer_point(const json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 2) return expected(path, "[x, y]", v);
  constexpr std::int64_t kMax = raster::kMaxLineCoordinate;
  auto x = get_integer(v[0], index(path, 0), -kMax, kMax);
  if (!x) return x.error();
  auto y = get_integer(v[1], index(path, 1), -kMax, kMax);
  if (!y) return y.error();
  return Point2i{*x, *y};
}

Result<Point2d> get_point(const json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 2) return expected(path, "[x, y]", v);
  auto x = get_finite(v[0], index(path, 0));
  if (!x) return x.error();
  auto y = get_finite(v[1], index(path, 1));
  if (!y) return y.error();
  return Point2d{*x, *y};
}

template <class Point, class Get>
Result<std::vector<Point>> get_points(const json& v, std::string_view path, Get get) {
  if (!v.is_array()) return expected(path, "an array of [x, y] points", v);
  std::vector<Point> points;
  points.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto p = get(v[i], index(path, i));
    if (!p) return p.error();
    points.push_back(*p);
  }
  return points;
}

// The position in `names` of the string `v`, with a did-you-mean hint when it is unknown.
Result<std::size_t> get_choice(const json& v, std::string_view path, std::string_view what,
                               Keys names) {
  if (!v.is_string()) return expected(path, "a string", v);
  const auto& s = v.get_ref<const std::string&>();
  std::size_t k = 0;
  for (std::string_view name : names) {
    if (name == s) return k;
    ++k;
  }
  std::string message = "unknown " + std::string(what) + " " + quote(s);
  if (auto hint = detail::closest_match(s, names))
    message += " (did you mean " + quote(*hint) + "?)";
  else
    message += " (expected " + list_names(names, "or") + ")";
  return fail(path, message);
}

}  // namespace parse_detail

namespace {

using namespace parse_detail;

// One of a fixed set of names.
template <class Enum>
struct Name {
  std::string_view name;
  Enum value;
};

template <class Enum, std::size_t N>
Result<Enum> get_name(const json& v, std::string_view path, std::string_view what,
                      const Name<Enum> (&names)[N], Keys spellings) {
  if (!v.is_string()) return expected(path, "a string", v);
  const auto& s = v.get_ref<const std::string&>();
  for (const auto& n : names)
    if (n.name == s) return n.value;
  std::string message = "unknown " + std::string(what) + " " + quote(s);
  if (auto hint = detail::closest_match(s, spellings))
    message += " (did you mean " + quote(*hint) + "?)";
  else
    message += " (expected " + list_names(spellings) + ")";
  return fail(path, message);
}

constexpr Name<LineAlgorithm> kLineAlgorithms[] = {{"midpoint", LineAlgorithm::midpoint},
                                                   {"dda", LineAlgorithm::dda}};
const Keys kLineAlgorithmNames = {"midpoint", "dda"};
constexpr Name<FillRule> kFillRules[] = {{"even-odd", FillRule::even_odd},
                                         {"nonzero", FillRule::nonzero}};
const Keys kFillRuleNames = {"even-odd", "nonzero"};
constexpr Name<PolygonAlgorithm> kPolygonAlgorithms[] = {
    {"scanline", PolygonAlgorithm::scanline}, {"half-space", PolygonAlgorithm::half_space}};
const Keys kPolygonAlgorithmNames = {"scanline", "half-space"};

// Reads the optional keys shared by several shapes; absent keys keep the defaults.
Status read_color(const json& shape, std::string_view path, Rgba8& color) {
  if (const json* v = find(shape, "color")) {
    auto c = get_color(*v, join(path, "color"));
    if (!c) return c.error();
    color = *c;
  }
  return {};
}
Status read_line_algorithm(const json& shape, std::string_view path, LineAlgorithm& algorithm) {
  if (const json* v = find(shape, "algorithm")) {
    auto a = get_name(*v, join(path, "algorithm"), "line algorithm", kLineAlgorithms,
                      kLineAlgorithmNames);
    if (!a) return a.error();
    algorithm = *a;
  }
  return {};
}

Result<Shape> parse_line(const json& v, std::string_view path) {
  if (auto s = check_keys(v, path, {"type", "from", "to", "color", "algorithm"}, "a line"); !s)
    return s.error();
  LineShape line;
  auto from = require(v, path, "from");
  if (!from) return from.error();
  auto to = require(v, path, "to");
  if (!to) return to.error();
  auto p = get_integer_point(**from, join(path, "from"));
  if (!p) return p.error();
  line.from = *p;
  p = get_integer_point(**to, join(path, "to"));
  if (!p) return p.error();
  line.to = *p;
  if (auto s = read_color(v, path, line.color); !s) return s.error();
  if (auto s = read_line_algorithm(v, path, line.algorithm); !s) return s.error();
  return Shape{std::move(line)};
}

Result<Shape> parse_polyline(const json& v, std::string_view path) {
  if (auto s =
          check_keys(v, path, {"type", "points", "closed", "color", "algorithm"}, "a polyline");
      !s)
    return s.error();
  PolylineShape polyline;
  auto points = require(v, path, "points");
  if (!points) return points.error();
  const std::string points_path = join(path, "points");
  auto list = get_points<Point2i>(**points, points_path, get_integer_point);
  if (!list) return list.error();
  if (list->empty()) return fail(points_path, "a polyline needs at least 1 point, got none");
  polyline.points = std::move(*list);
  if (const json* closed = find(v, "closed")) {
    auto b = get_bool(*closed, join(path, "closed"));
    if (!b) return b.error();
    polyline.closed = *b;
  }
  if (auto s = read_color(v, path, polyline.color); !s) return s.error();
  if (auto s = read_line_algorithm(v, path, polyline.algorithm); !s) return s.error();
  return Shape{std::move(polyline)};
}

Result<Shape> parse_polygon(const json& v, std::string_view path) {
  if (auto s =
          check_keys(v, path, {"type", "points", "color", "fill_rule", "algorithm"}, "a polygon");
      !s)
    return s.error();
  PolygonShape polygon;
  auto points = require(v, path, "points");
  if (!points) return points.error();
  const std::string points_path = join(path, "points");
  auto list = get_points<Point2d>(**points, points_path, get_point);
  if (!list) return list.error();
  if (list->size() < 3)
    return fail(points_path,
                "a polygon needs at least 3 points, got " + std::to_string(list->size()));
  polygon.points = std::move(*list);
  if (auto s = read_color(v, path, polygon.color); !s) return s.error();
  if (const json* rule = find(v, "fill_rule")) {
    auto r = get_name(*rule, join(path, "fill_rule"), "fill rule", kFillRules, kFillRuleNames);
    if (!r) return r.error();
    polygon.fill_rule = *r;
  }
  if (const json* algorithm = find(v, "algorithm")) {
    const std::string algorithm_path = join(path, "algorithm");
    auto a = get_name(*algorithm, algorithm_path, "polygon algorithm", kPolygonAlgorithms,
                      kPolygonAlgorithmNames);
    if (!a) return a.error();
    polygon.algorithm = *a;
  }
  return Shape{std::move(polygon)};
}

Result<raster::Connectivity> read_connectivity(const json& shape, std::string_view path) {
  const json* v = find(shape, "connectivity");
  if (!v) return raster::Connectivity::four;
  const std::string p = join(path, "connectivity");
  if (!v->is_number()) return expected(p, "4 or 8", *v);
  const double d = v->get<double>();
  if (d == 4) return raster::Connectivity::four;
  if (d == 8) return raster::Connectivity::eight;
  return expected(p, "4 or 8", *v);
}

Result<Point2i> read_seed(const json& v, std::string_view path) {
  auto seed = require(v, path, "seed");
  if (!seed) return seed.error();
  return get_integer_point(**seed, join(path, "seed"));
}

Result<Shape> parse_flood_fill(const json& v, std::string_view path) {
  if (auto s = check_keys(v, path, {"type", "seed", "color", "connectivity"}, "a flood fill"); !s)
    return s.error();
  FloodFillShape fill;
  auto seed = read_seed(v, path);
  if (!seed) return seed.error();
  fill.seed = *seed;
  if (auto s = read_color(v, path, fill.color); !s) return s.error();
  auto connectivity = read_connectivity(v, path);
  if (!connectivity) return connectivity.error();
  fill.connectivity = *connectivity;
  return Shape{std::move(fill)};
}

Result<Shape> parse_boundary_fill(const json& v, std::string_view path) {
  if (auto s = check_keys(v, path, {"type", "seed", "boundary", "color", "connectivity"},
                          "a boundary fill");
      !s)
    return s.error();
  BoundaryFillShape fill;
  auto seed = read_seed(v, path);
  if (!seed) return seed.error();
  fill.seed = *seed;
  auto boundary = require(v, path, "boundary");
  if (!boundary) return boundary.error();
  auto c = get_color(**boundary, join(path, "boundary"));
  if (!c) return c.error();
  fill.boundary = *c;
  if (auto s = read_color(v, path, fill.color); !s) return s.error();
  auto connectivity = read_connectivity(v, path);
  if (!connectivity) return connectivity.error();
  fill.connectivity = *connectivity;
  return Shape{std::move(fill)};
}

// [xmin, ymin, xmax, ymax] of finite numbers with xmin <= xmax and ymin <= ymax.
Result<std::array<double, 4>> get_window(const json& v, std::string_view path) {
  if (!v.is_array() || v.size() != 4) return expected(path, "[xmin, ymin, xmax, ymax]", v);
  std::array<double, 4> w{};
  for (std::size_t k = 0; k < 4; ++k) {
    auto d = get_finite(v[k], index(path, k));
    if (!d) return d.error();
    w[k] = *d;
  }
  if (w[0] > w[2] || w[1] > w[3])
    return fail(path, "expected xmin <= xmax and ymin <= ymax, got " + describe(v));
  return w;
}

Result<Shape> parse_dither(const json& v, std::string_view path) {
  if (auto s = check_keys(v, path,
                          {"type", "region", "method", "levels", "cell", "cell_order",
                           "diffuse_cells", "matrix", "noise_size", "seed", "serpentine", "linear"},
                          "a dither");
      !s)
    return s.error();
  DitherShape dither;
  if (const json* region = find(v, "region")) {
    auto w = get_window(*region, join(path, "region"));
    if (!w) return w.error();
    dither.whole_canvas = false;
    dither.xmin = (*w)[0], dither.ymin = (*w)[1], dither.xmax = (*w)[2], dither.ymax = (*w)[3];
  }
  halftone::DitherSpec& spec = dither.spec;
  auto method = require(v, path, "method");
  if (!method) return method.error();
  const std::string method_path = join(path, "method");
  std::vector<std::string_view> method_names;
  for (halftone::DitherMethod m : halftone::dither_methods())
    method_names.push_back(halftone::method_name(m));
  if (!(*method)->is_string()) return expected(method_path, "a method name", **method);
  auto parsed_method = halftone::parse_dither_method((*method)->get_ref<const std::string&>());
  if (!parsed_method) {
    std::string message = "unknown dithering method " + describe(**method);
    if (auto hint = detail::closest_match((*method)->get_ref<const std::string&>(), method_names))
      message += " (did you mean " + quote(*hint) + "?)";
    return fail(method_path, message);
  }
  spec.method = *parsed_method;
  struct IntegerKey {
    std::string_view key;
    int* target;
    int lo, hi;
  };
  for (IntegerKey k :
       {IntegerKey{"levels", &spec.levels, 2, 256}, IntegerKey{"cell", &spec.cell, 1, 16},
        IntegerKey{"matrix", &spec.matrix, 2, 256},
        IntegerKey{"noise_size", &spec.noise_size, 2, 128}}) {
    if (const json* value = find(v, k.key)) {
      auto n = get_integer(*value, join(path, k.key), k.lo, k.hi);
      if (!n) return n.error();
      *k.target = int(*n);
    }
  }
  if (const json* seed = find(v, "seed")) {
    auto n = get_integer(*seed, join(path, "seed"), 0, std::int64_t(1) << 53);
    if (!n) return n.error();
    spec.seed = std::uint64_t(*n);
  }
  for (auto [key, target] :
       {std::pair{"diffuse_cells", &spec.diffuse_cells}, std::pair{"serpentine", &spec.serpentine},
        std::pair{"linear", &spec.linear_light}}) {
    if (const json* value = find(v, key)) {
      auto b = get_bool(*value, join(path, key));
      if (!b) return b.error();
      *target = *b;
    }
  }
  if (const json* order = find(v, "cell_order")) {
    const std::string order_path = join(path, "cell_order");
    std::optional<halftone::CellOrder> parsed;
    if (order->is_string())
      parsed = halftone::parse_cell_order(order->get_ref<const std::string&>());
    if (!parsed) return expected(order_path, "\"clustered\", \"dispersed\" or \"random\"", *order);
    spec.cell_order = *parsed;
  }
  // The spec's own check speaks of command-line options ("--noise-size"); here they are
  // keys ("noise_size").
  if (Status s = halftone::check_spec(spec); !s) {
    std::string message = s.message();
    for (std::size_t at = message.find("--"); at != std::string::npos; at = message.find("--")) {
      message.erase(at, 2);
      for (std::size_t k = at; k < message.size() && message[k] != ' '; ++k)
        if (message[k] == '-') message[k] = '_';
    }
    return fail(path, message);
  }
  return Shape{std::move(dither)};
}

Result<Shape> parse_chromaticity_diagram(const json& v, std::string_view path) {
  if (auto s =
          check_keys(v, path, {"type", "region", "gamuts", "background"}, "a chromaticity diagram");
      !s)
    return s.error();
  ChromaticityDiagramShape diagram;
  auto region = require(v, path, "region");
  if (!region) return region.error();
  const std::string region_path = join(path, "region");
  if (!(*region)->is_array() || (*region)->size() != 4)
    return expected(region_path, "[xmin, ymin, xmax, ymax]", **region);
  std::int64_t r[4];
  for (std::size_t k = 0; k < 4; ++k) {
    auto n = get_integer((**region)[k], index(region_path, k), -kMaxImageSide, 2 * kMaxImageSide);
    if (!n) return n.error();
    r[k] = *n;
  }
  if (r[2] - r[0] < 16 || r[3] - r[1] < 16)
    return fail(region_path,
                "expected a region at least 16 pixels wide and high, got " + describe(**region));
  diagram.xmin = r[0], diagram.ymin = r[1], diagram.xmax = r[2], diagram.ymax = r[3];
  if (const json* gamuts = find(v, "gamuts")) {
    const std::string gamuts_path = join(path, "gamuts");
    if (!gamuts->is_array()) return expected(gamuts_path, "an array of gamut names", *gamuts);
    diagram.gamuts.clear();
    for (std::size_t k = 0; k < gamuts->size(); ++k) {
      const json& g = (*gamuts)[k];
      if (!g.is_string() || !color::find_gamut(g.get_ref<const std::string&>()))
        return expected(index(gamuts_path, k), "\"srgb\", \"adobe-rgb\" or \"rec2020\"", g);
      diagram.gamuts.push_back(g.get<std::string>());
    }
  }
  if (const json* background = find(v, "background")) {
    auto c = get_color(*background, join(path, "background"));
    if (!c) return c.error();
    diagram.background = *c;
  }
  return Shape{std::move(diagram)};
}

// The fractal module reads the shape's keys; its messages name places inside the shape
// ("maps[2].matrix: ..."), which are joined to the shape's own path.
Result<Shape> parse_ifs(const json& v, std::string_view path) {
  json keys = v;
  keys.erase("type");
  std::string text;
  try {
    text = keys.dump();
  } catch (const json::exception& e) {
    return fail(path, std::string("cannot read the shape: ") + e.what());
  }
  auto spec = fractal::parse_ifs_spec(text);
  auto place = [&](const std::string& message) {
    const std::size_t colon = message.find(": ");
    const bool names_a_key = colon != std::string::npos && colon > 0 &&
                             message.substr(0, colon).find(' ') == std::string::npos;
    return names_a_key ? make_error(std::string(path) + "." + message)
                       : make_error(std::string(path) + ": " + message);
  };
  if (!spec) return place(spec.error().message);
  if (Status s = fractal::check_contractive(spec->ifs); !s) return place(s.message());
  IfsShape shape;
  shape.ifs = std::move(spec->ifs);
  shape.deterministic = spec->method == "deterministic";
  if (spec->points) shape.points = *spec->points;
  if (spec->iterations) shape.iterations = *spec->iterations;
  if (spec->warmup) shape.warmup = *spec->warmup;
  if (spec->seed) shape.seed = *spec->seed;
  if (spec->weights) shape.weights = *spec->weights;
  if (spec->color)
    shape.color = {(*spec->color)[0], (*spec->color)[1], (*spec->color)[2], (*spec->color)[3]};
  if (spec->region) {
    shape.whole_canvas = false;
    shape.region = *spec->region;
  }
  if (!shape.deterministic && !shape.ifs.condensation.empty())
    return fail(path, "condensation sets need \"method\": \"deterministic\"");
  return Shape{std::move(shape)};
}

constexpr Name<raster::LineClipper> kLineClippers[] = {
    {"cohen-sutherland", raster::LineClipper::cohen_sutherland},
    {"liang-barsky", raster::LineClipper::liang_barsky}};
const Keys kLineClipperNames = {"cohen-sutherland", "liang-barsky"};
constexpr Name<PolygonClipAlgorithm> kPolygonClippers[] = {
    {"sutherland-hodgman", PolygonClipAlgorithm::sutherland_hodgman},
    {"weiler-atherton", PolygonClipAlgorithm::weiler_atherton}};
const Keys kPolygonClipperNames = {"sutherland-hodgman", "weiler-atherton"};

Result<std::vector<Shape>> parse_shape_list(const json& v, std::string_view path, int depth,
                                            std::string_view folder);

Result<Shape> parse_clip(const json& v, std::string_view path, int depth, std::string_view folder) {
  if (auto s = check_keys(
          v, path, {"type", "window", "line_algorithm", "polygon_algorithm", "shapes"}, "a clip");
      !s)
    return s.error();
  ClipShape clip;
  auto window = require(v, path, "window");
  if (!window) return window.error();
  auto window_value = get_window(**window, join(path, "window"));
  if (!window_value) return window_value.error();
  const std::array<double, 4>& w = *window_value;
  clip.xmin = w[0], clip.ymin = w[1], clip.xmax = w[2], clip.ymax = w[3];
  if (const json* a = find(v, "line_algorithm")) {
    auto r = get_name(*a, join(path, "line_algorithm"), "line clipping algorithm", kLineClippers,
                      kLineClipperNames);
    if (!r) return r.error();
    clip.line_algorithm = *r;
  }
  if (const json* a = find(v, "polygon_algorithm")) {
    auto r = get_name(*a, join(path, "polygon_algorithm"), "polygon clipping algorithm",
                      kPolygonClippers, kPolygonClipperNames);
    if (!r) return r.error();
    clip.polygon_algorithm = *r;
  }
  auto shapes = require(v, path, "shapes");
  if (!shapes) return shapes.error();
  auto list = parse_shape_list(**shapes, join(path, "shapes"), depth + 1, folder);
  if (!list) return list.error();
  clip.shapes = std::move(*list);
  return Shape{std::move(clip)};
}

// {"about": [x, y]} inside an OP's object, default [0, 0].
Result<Point2d> read_about(const json& op, std::string_view path) {
  const json* about = find(op, "about");
  if (!about) return Point2d{0, 0};
  return get_point(*about, join(path, "about"));
}

Result<Vec2d> get_vector(const json& v, std::string_view path) {
  auto p = get_point(v, path);
  if (!p) return p.error();
  return Vec2d{p->x, p->y};
}

// Reads `key` of `op` as a number.
Result<double> read_number(const json& op, std::string_view path, std::string_view key) {
  auto v = require(op, path, key);
  if (!v) return v.error();
  return get_finite(**v, join(path, key));
}

Result<Mat3> checked(Result<Mat3> m, std::string_view path) {
  if (!m) return fail(path, m.error().message);
  return m;
}

Result<std::vector<Point2d>> get_three_points(const json& v, std::string_view path) {
  auto points = get_points<Point2d>(v, path, get_point);
  if (!points) return points.error();
  if (points->size() != 3) return expected(path, "three points [[x, y], [x, y], [x, y]]", v);
  return points;
}

const Keys kTransformOps = {"translate", "rotate",  "scale",  "scale_along",
                            "shear",     "reflect", "matrix", "map"};

Result<Mat3> parse_transform_op(const json& v, std::string_view path) {
  if (!v.is_object() || v.size() != 1)
    return expected(path, "an object with one OP (" + list_names(kTransformOps) + ")", v);
  const std::string& op = v.begin().key();
  const json& arg = v.begin().value();
  const std::string p = join(path, op);
  if (op == "translate") {
    auto d = get_vector(arg, p);
    if (!d) return d.error();
    return geometry::translation(*d);
  }
  if (op == "matrix") {
    if (!arg.is_array() || arg.size() != 6) return expected(p, "[a, b, c, d, e, f]", arg);
    double m[6];
    for (std::size_t k = 0; k < 6; ++k) {
      auto d = get_finite(arg[k], index(p, k));
      if (!d) return d.error();
      m[k] = *d;
    }
    return Mat3::affine(m[0], m[1], m[2], m[3], m[4], m[5]);
  }
  if (op == "reflect") {
    if (!arg.is_object()) return expected(p, "{\"through\": [[x0, y0], [x1, y1]]}", arg);
    if (auto s = check_keys(arg, p, {"through"}, "reflect"); !s) return s.error();
    auto through = require(arg, p, "through");
    if (!through) return through.error();
    const std::string tp = join(p, "through");
    auto points = get_points<Point2d>(**through, tp, get_point);
    if (!points) return points.error();
    if (points->size() != 2) return expected(tp, "two points [[x0, y0], [x1, y1]]", **through);
    return checked(geometry::reflection((*points)[0], (*points)[1]), tp);
  }
  if (op == "map") {
    if (!arg.is_object()) return expected(p, "{\"from\": [3 points], \"to\": [3 points]}", arg);
    if (auto s = check_keys(arg, p, {"from", "to"}, "map"); !s) return s.error();
    auto from = require(arg, p, "from");
    if (!from) return from.error();
    auto to = require(arg, p, "to");
    if (!to) return to.error();
    auto a = get_three_points(**from, join(p, "from"));
    if (!a) return a.error();
    auto b = get_three_points(**to, join(p, "to"));
    if (!b) return b.error();
    return checked(geometry::affine_from_points(std::span<const Point2d, 3>(a->data(), 3),
                                                std::span<const Point2d, 3>(b->data(), 3)),
                   join(p, "from"));
  }
  if (op == "rotate" || op == "scale" || op == "scale_along" || op == "shear") {
    if (!arg.is_object()) return expected(p, "an object", arg);
    static const Keys kRotateKeys = {"degrees", "about"};
    static const Keys kScaleKeys = {"factor", "about"};
    static const Keys kVectorKeys = {"vector", "factor", "about"};
    const Keys& keys = op == "rotate" ? kRotateKeys : op == "scale" ? kScaleKeys : kVectorKeys;
    if (auto s = check_keys(arg, p, keys, op); !s) return s.error();
    auto about = read_about(arg, p);
    if (!about) return about.error();
    if (op == "rotate") {
      auto degrees = read_number(arg, p, "degrees");
      if (!degrees) return degrees.error();
      return geometry::rotation(*degrees, *about);
    }
    if (op == "scale") {
      auto factor = require(arg, p, "factor");
      if (!factor) return factor.error();
      const std::string fp = join(p, "factor");
      if ((*factor)->is_array()) {
        auto f = get_vector(**factor, fp);
        if (!f) return expected(fp, "a number s or [sx, sy]", **factor);
        return geometry::scaling(*f, *about);
      }
      auto f = get_finite(**factor, fp);
      if (!f) return expected(fp, "a number s or [sx, sy]", **factor);
      return geometry::scaling({*f, *f}, *about);
    }
    auto vector = require(arg, p, "vector");
    if (!vector) return vector.error();
    const std::string vp = join(p, "vector");
    auto dir = get_vector(**vector, vp);
    if (!dir) return dir.error();
    auto factor = read_number(arg, p, "factor");
    if (!factor) return factor.error();
    if (op == "scale_along") return checked(geometry::scaling_along(*dir, *factor, *about), vp);
    return checked(geometry::shear(*dir, *factor, *about), vp);
  }
  std::string message = "unknown transform " + quote(op);
  if (auto hint = detail::closest_match(op, kTransformOps))
    message += " (did you mean " + quote(*hint) + "?)";
  else
    message += " (expected " + list_names(kTransformOps) + ")";
  return fail(path, message);
}

Result<Shape> parse_group(const json& v, std::string_view path, int depth,
                          std::string_view folder) {
  if (auto s = check_keys(v, path, {"type", "transform", "shapes"}, "a group"); !s)
    return s.error();
  GroupShape group;
  if (const json* ops = find(v, "transform")) {
    const std::string tp = join(path, "transform");
    if (!ops->is_array()) return expected(tp, "an array of OPs", *ops);
    for (std::size_t k = 0; k < ops->size(); ++k) {
      auto m = parse_transform_op((*ops)[k], index(tp, k));
      if (!m) return m.error();
      group.transform = *m * group.transform;  // later OPs act after earlier ones
    }
  }
  auto shapes = require(v, path, "shapes");
  if (!shapes) return shapes.error();
  auto list = parse_shape_list(**shapes, join(path, "shapes"), depth + 1, folder);
  if (!list) return list.error();
  group.shapes = std::move(*list);
  return Shape{std::move(group)};
}

const Keys kShapeTypes = {
    "line", "polyline", "polygon", "flood_fill", "boundary_fill", "dither", "chromaticity_diagram",
    "ifs",  "scene3d",  "clip",    "group"};

// `depth` counts the clips and groups around the shape; bounded, so this recursion is too.
Result<Shape> parse_shape(const json& v, std::string_view path, int depth,
                          std::string_view folder) {
  if (!v.is_object()) return expected(path, "a shape object with a \"type\"", v);
  auto type = require(v, path, "type");
  if (!type) return type.error();
  const std::string type_path = join(path, "type");
  if (!(*type)->is_string()) return expected(type_path, "a string", **type);
  const auto& name = (*type)->get_ref<const std::string&>();
  if (name == "line") return parse_line(v, path);
  if (name == "polyline") return parse_polyline(v, path);
  if (name == "polygon") return parse_polygon(v, path);
  if (name == "flood_fill") return parse_flood_fill(v, path);
  if (name == "boundary_fill") return parse_boundary_fill(v, path);
  if (name == "dither") return parse_dither(v, path);
  if (name == "chromaticity_diagram") return parse_chromaticity_diagram(v, path);
  if (name == "ifs") return parse_ifs(v, path);
  if (name == "scene3d") {
    auto shape = parse_scene3d(v, path, folder);
    if (!shape) return shape.error();
    return Shape{std::move(*shape)};
  }
  if (name == "clip" || name == "group") {
    if (depth >= kMaxNesting)
      return fail(
          path, "clips and groups nest more than " + std::to_string(kMaxNesting) + " levels deep");
    return name == "clip" ? parse_clip(v, path, depth, folder)
                          : parse_group(v, path, depth, folder);
  }
  std::string message = "unknown shape type " + quote(name);
  if (auto hint =
          detail::closest_match(name, {"line", "polyline", "polygon", "flood_fill", "boundary_fill",
                                       "dither", "clip", "group", "ifs", "scene3d"}))
    message += " (did you mean " + quote(*hint) + "?)";
  else
    message += " (expected " + list_names(kShapeTypes) + ")";
  return fail(type_path, message);
}

Result<std::vector<Shape>> parse_shape_list(const json& v, std::string_view path, int depth,
                                            std::string_view folder) {
  if (!v.is_array()) return expected(path, "an array of shapes", v);
  std::vector<Shape> shapes;
  shapes.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto shape = parse_shape(v[i], index(path, i), depth, folder);
    if (!shape) return shape.error();
    shapes.push_back(std::move(*shape));
  }
  return shapes;
}

Result<Canvas> parse_canvas(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "an object like {\"width\": 256, \"height\": 256}", v);
  if (auto s = check_keys(v, path, {"width", "height", "background"}, "the canvas"); !s)
    return s.error();
  Canvas canvas;
  auto width = require(v, path, "width");
  if (!width) return width.error();
  auto height = require(v, path, "height");
  if (!height) return height.error();
  // Checked here, before any pixel is allocated.
  auto w = get_integer(**width, join(path, "width"), 1, kMaxImageSide);
  if (!w) return w.error();
  auto h = get_integer(**height, join(path, "height"), 1, kMaxImageSide);
  if (!h) return h.error();
  canvas.width = int(*w);
  canvas.height = int(*h);
  if (const json* background = find(v, "background")) {
    auto c = get_color(*background, join(path, "background"));
    if (!c) return c.error();
    canvas.background = *c;
  }
  return canvas;
}

Result<AnimationSettings> parse_animation_settings(const json& v, std::string_view path) {
  if (!v.is_object()) return expected(path, "an animation object", v);
  if (auto s = check_keys(v, path, {"fps", "duration"}, "the animation settings"); !s)
    return s.error();
  AnimationSettings settings;
  if (const json* fps = find(v, "fps")) {
    auto d = get_finite(*fps, join(path, "fps"));
    if (!d) return d.error();
    if (!(*d > 0 && *d <= 1000))
      return fail(join(path, "fps"), describe(*fps) + " is out of range (0, 1000]");
    settings.fps = *d;
  }
  if (const json* duration = find(v, "duration")) {
    auto d = get_finite(*duration, join(path, "duration"));
    if (!d) return d.error();
    if (!(*d >= 0 && *d <= 1e6))
      return fail(join(path, "duration"), describe(*duration) + " is out of range [0, 1000000]");
    settings.duration = *d;
  }
  if (settings.duration && *settings.duration * settings.fps > double(kMaxFrames))
    return fail(path, "duration x fps is more than " + std::to_string(kMaxFrames) + " frames");
  return settings;
}

Result<Scene> parse_document(const json& root, std::string_view folder) {
  if (!root.is_object()) return expected("", "a scene object with \"canvas\" and \"shapes\"", root);
  if (auto s = check_keys(root, "", {"canvas", "animation", "shapes"}, "a scene"); !s)
    return s.error();
  Scene scene;
  auto canvas_value = require(root, "", "canvas");
  if (!canvas_value) return canvas_value.error();
  auto canvas = parse_canvas(**canvas_value, "canvas");
  if (!canvas) return canvas.error();
  scene.canvas = *canvas;
  if (const json* animation = find(root, "animation")) {
    auto settings = parse_animation_settings(*animation, "animation");
    if (!settings) return settings.error();
    scene.animation = *settings;
  }
  if (const json* shapes = find(root, "shapes")) {
    auto list = parse_shape_list(*shapes, "shapes", 0, folder);
    if (!list) return list.error();
    scene.shapes = std::move(*list);
  }
  return scene;
}

// Follows the parser's events to know the path of the value being read, which the JSON
// library's own messages lack, and to catch duplicate keys (which it would silently merge,
// keeping the last).
class PathTracker {
 public:
  bool on_event(json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back({true, 0, {}, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back({false, 0, {}, {}});
        break;
      case json::parse_event_t::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && !duplicate_)
          duplicate_ = fail(path(frames_.size() - 1), "duplicate key " + quote(f.key));
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        advance();
        break;
      case json::parse_event_t::value:
        advance();
        break;
    }
    return true;
  }

  // The path of the value the parser is reading now.
  std::string current_path() const { return path(frames_.size()); }
  const std::optional<Error>& duplicate() const { return duplicate_; }

 private:
  struct Frame {
    bool object;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  void advance() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  // The path of the container at depth `depth` (0 is the document itself).
  std::string path(std::size_t depth) const {
    std::string out;
    for (std::size_t d = 0; d < depth; ++d)
      out = frames_[d].object ? join(out, frames_[d].key) : index(out, frames_[d].index);
    return out;
  }

  std::vector<Frame> frames_;
  std::optional<Error> duplicate_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 4: syntax error ..." to
// "line 1, column 4: invalid JSON: syntax error ...".
std::string parse_error_message(const std::string& what) {
  const std::string marker = "parse error at ";
  const std::size_t at = what.find(marker);
  const std::size_t colon = at == std::string::npos ? at : what.find(": ", at);
  if (colon == std::string::npos) return "invalid JSON: " + what;
  const std::size_t start = at + marker.size();
  return what.substr(start, colon - start) + ": invalid JSON: " + what.substr(colon + 2);
}

}  // namespace

Result<Scene> parse_scene(std::string_view text, std::string_view source_name) {
  const std::string prefix = std::string(source_name) + ": ";
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    return make_error(prefix + "empty input: expected a JSON scene object");
  PathTracker tracker;
  json root;
  try {
    root = json::parse(
        text.begin(), text.end(),
        [&tracker](int, json::parse_event_t event, json& parsed) {
          return tracker.on_event(event, parsed);
        },
        /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    return make_error(prefix + parse_error_message(e.what()));
  } catch (const json::out_of_range& e) {
    // Number literals beyond the range of a double (1e999) are reported here.
    std::string what = e.what();
    const std::size_t quote = what.find('\'');
    std::string literal = quote == std::string::npos ? "" : what.substr(quote);
    if (!literal.empty() && literal.back() == '\'') literal = literal.substr(1, literal.size() - 2);
    std::string path = tracker.current_path();
    std::string message = "the number " + literal + " is too large (beyond the range of a double)";
    return make_error(prefix + (path.empty() ? message : path + ": " + message));
  } catch (const json::exception& e) {
    return make_error(prefix + "invalid JSON: " + e.what());
  }
  if (tracker.duplicate()) return make_error(prefix + tracker.duplicate()->message);
  auto scene = parse_document(root, source_folder(source_name));
  if (!scene) return make_error(prefix + scene.error().message);
  resolve_obj_paths(scene->shapes, source_name);
  return scene;
}

}  // namespace rastrum::scene
