// The JSON form of an IFS. nlohmann-json stays private to this file.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "rastrum/fractal/ifs.hpp"

namespace rastrum::fractal {
namespace {

using nlohmann::json;

std::string shown(const json& v) {
  std::string s = v.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

Error at(const std::string& place, const std::string& what) {
  return make_error(place + ": " + what);
}

Result<double> number(const json& v, const std::string& place) {
  if (!v.is_number()) return at(place, "expected a number, got " + shown(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) return at(place, "expected a finite number, got " + shown(v));
  return d;
}

Result<std::uint64_t> count(const json& v, const std::string& place, std::uint64_t max) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    return at(place, "expected a whole number >= 0, got " + shown(v));
  const std::uint64_t n = v.get<std::uint64_t>();
  if (n > max)
    return at(place, std::to_string(n) + " is more than the " + std::to_string(max) + " allowed");
  return n;
}

Result<std::vector<double>> numbers(const json& v, const std::string& place, std::size_t n) {
  if (!v.is_array() || v.size() != n)
    return at(place, "expected " + std::to_string(n) + " numbers, got " + shown(v));
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    auto d = number(v[i], place + "[" + std::to_string(i) + "]");
    if (!d) return d.error();
    out.push_back(*d);
  }
  return out;
}

Status only_keys(const json& obj, const std::string& place,
                 std::initializer_list<const char*> keys) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* k : keys)
      known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : keys)
        list += std::string(list.empty() ? "" : ", ") + k;
      return at(place.empty() ? it.key() : place + "." + it.key(),
                "unknown key (known: " + list + ")");
    }
  }
  return {};
}

Result<std::array<std::uint8_t, 4>> color(const json& v, const std::string& place) {
  std::array<std::uint8_t, 4> rgba{0, 0, 0, 255};
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    const bool ok_length = s.size() == 7 || s.size() == 9;
    bool hex = ok_length && s[0] == '#';
    for (std::size_t i = 1; hex && i < s.size(); ++i)
      hex = std::isxdigit(static_cast<unsigned char>(s[i])) != 0;
    if (!hex) return at(place, "expected \"#rrggbb\" or \"#rrggbbaa\", got " + shown(v));
    for (std::size_t c = 0; c * 2 + 1 < s.size(); ++c)
      rgba[c] = std::uint8_t(std::stoi(s.substr(1 + 2 * c, 2), nullptr, 16));
    return rgba;
  }
  if (!v.is_array() || (v.size() != 3 && v.size() != 4))
    return at(place, "expected a colour (\"#rrggbb\" or [r, g, b(, a)]), got " + shown(v));
  for (std::size_t c = 0; c < v.size(); ++c) {
    auto n = count(v[c], place + "[" + std::to_string(c) + "]", 255);
    if (!n) return n.error();
    rgba[c] = std::uint8_t(*n);
  }
  return rgba;
}

Status read_maps(const json& maps, Ifs& ifs) {
  if (!maps.is_array() || maps.empty()) return at("maps", "expected a non-empty array of maps");
  if (maps.size() > kMaxMaps)
    return at("maps", std::to_string(maps.size()) + " maps, more than the " +
                          std::to_string(kMaxMaps) + " allowed");
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const std::string place = "maps[" + std::to_string(k) + "]";
    const json& m = maps[k];
    if (!m.is_object()) return at(place, "expected an object {\"matrix\": [...]}, got " + shown(m));
    if (Status s = only_keys(m, place, {"matrix", "probability"}); !s) return s;
    if (!m.contains("matrix")) return at(place, "missing \"matrix\"");
    auto e = numbers(m["matrix"], place + ".matrix", 6);
    if (!e) return e.error();
    IfsMap map{Mat3::affine((*e)[0], (*e)[1], (*e)[2], (*e)[3], (*e)[4], (*e)[5]), std::nullopt};
    const double factor = contraction_factor(map.transform);
    if (!(factor < 1)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", factor);
      return at(place + ".matrix",
                std::string("not contractive: it stretches distances by up to ") + buf);
    }
    if (m.contains("probability")) {
      auto p = number(m["probability"], place + ".probability");
      if (!p) return p.error();
      if (*p < 0)
        return at(place + ".probability", "expected a number >= 0, got " + shown(m["probability"]));
      map.probability = *p;
    }
    ifs.maps.push_back(map);
  }
  return {};
}

Status read_condensation(const json& shapes, Ifs& ifs) {
  if (!shapes.is_array()) return at("condensation", "expected an array of polygons");
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const std::string place = "condensation[" + std::to_string(k) + "]";
    const json& s = shapes[k];
    if (!s.is_object()) return at(place, "expected {\"type\": \"polygon\", \"points\": [...]}");
    if (Status st = only_keys(s, place, {"type", "points"}); !st) return st;
    if (!s.contains("type") || s["type"] != "polygon")
      return at(place + ".type", "expected \"polygon\"");
    if (!s.contains("points") || !s["points"].is_array() || s["points"].size() < 3)
      return at(place + ".points", "expected at least 3 points [[x, y], ...]");
    std::vector<Point2d> polygon;
    for (std::size_t i = 0; i < s["points"].size(); ++i) {
      auto xy = numbers(s["points"][i], place + ".points[" + std::to_string(i) + "]", 2);
      if (!xy) return xy.error();
      polygon.push_back({(*xy)[0], (*xy)[1]});
    }
    ifs.condensation.push_back(std::move(polygon));
  }
  return {};
}

}  // namespace

Result<IfsSpec> parse_ifs_spec(std::string_view text) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return make_error("invalid JSON at byte " + std::to_string(e.byte));
  } catch (const json::out_of_range&) {
    // Number literals beyond the range of a double (1e999) are reported here.
    return make_error("invalid JSON: a number is too large (beyond the range of a double)");
  } catch (const json::exception& e) {
    return make_error(std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object()) return make_error("expected a JSON object with \"preset\" or \"maps\"");
  if (Status s = only_keys(doc, "",
                           {"preset", "maps", "condensation", "method", "points", "iterations",
                            "warmup", "seed", "weights", "color", "region"});
      !s)
    return s.error();
  IfsSpec spec;
  if (doc.contains("preset") && doc.contains("maps"))
    return at("preset", "give either \"preset\" or \"maps\", not both");
  if (doc.contains("preset")) {
    if (!doc["preset"].is_string())
      return at("preset", "expected a name, got " + shown(doc["preset"]));
    auto preset = ifs_preset(doc["preset"].get<std::string>());
    if (!preset) return at("preset", preset.error().message);
    spec.ifs = std::move(*preset);
    spec.preset = doc["preset"].get<std::string>();
  } else if (doc.contains("maps")) {
    if (Status s = read_maps(doc["maps"], spec.ifs); !s) return s.error();
  } else {
    return make_error("expected \"preset\" or \"maps\"");
  }
  if (doc.contains("condensation"))
    if (Status s = read_condensation(doc["condensation"], spec.ifs); !s) return s.error();
  if (doc.contains("method")) {
    const json& m = doc["method"];
    if (m != "chaos" && m != "deterministic")
      return at("method", "expected \"chaos\" or \"deterministic\", got " + shown(m));
    spec.method = m.get<std::string>();
  }
  if (doc.contains("weights")) {
    const json& w = doc["weights"];
    if (w != "area" && w != "equal")
      return at("weights", "expected \"area\" or \"equal\", got " + shown(w));
    spec.weights = w == "area" ? MapWeights::area : MapWeights::equal;
  }
  if (doc.contains("points")) {
    auto n = count(doc["points"], "points", std::numeric_limits<std::uint32_t>::max());
    if (!n) return n.error();
    spec.points = *n;
  }
  if (doc.contains("iterations")) {
    auto n = count(doc["iterations"], "iterations", 10000);
    if (!n) return n.error();
    spec.iterations = int(*n);
  }
  if (doc.contains("warmup")) {
    auto n = count(doc["warmup"], "warmup", 1000000);
    if (!n) return n.error();
    spec.warmup = int(*n);
  }
  if (doc.contains("seed")) {
    auto n = count(doc["seed"], "seed", std::numeric_limits<std::uint64_t>::max());
    if (!n) return n.error();
    spec.seed = *n;
  }
  if (doc.contains("color")) {
    auto c = color(doc["color"], "color");
    if (!c) return c.error();
    spec.color = *c;
  }
  if (doc.contains("region")) {
    auto r = numbers(doc["region"], "region", 4);
    if (!r) return r.error();
    if (!((*r)[2] > (*r)[0]) || !((*r)[3] > (*r)[1]))
      return at("region", "expected [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    spec.region = std::array<double, 4>{(*r)[0], (*r)[1], (*r)[2], (*r)[3]};
  }
  if (Status s = check_contractive(spec.ifs); !s) return s.error();
  return spec;
}

Result<Ifs> parse_ifs_json(std::string_view text) {
  auto spec = parse_ifs_spec(text);
  if (!spec) return spec.error();
  return std::move(spec->ifs);
}

}  // namespace rastrum::fractal
