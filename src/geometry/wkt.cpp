// WKT reader and writer for polygons. The reader is a loop over a fixed grammar (WKT
// nests at most three parentheses deep here), so its stack does not depend on the input.
#include "rastrum/geometry/wkt.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <system_error>

namespace rastrum::geometry {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
char to_upper(char c) {
  return c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c;
}

// Longest word quoted in a message, so that a message stays short and on one line.
constexpr std::size_t kMaxQuotedWord = 24;

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  Result<MultiPolygon> read() {
    skip_space();
    const std::size_t word_at = pos_;
    const std::string word = read_word();
    bool multi = false;
    if (word == "MULTIPOLYGON")
      multi = true;
    else if (word != "POLYGON")
      return fail_found("expected POLYGON or MULTIPOLYGON", word, word_at);

    MultiPolygon result;
    if (auto empty = read_empty_or_open(); !empty) {
      return empty.error();
    } else if (!*empty) {
      if (multi) {
        if (auto status = read_multipolygon_body(result); !status) return status.error();
      } else {
        Polygon polygon;
        if (auto status = read_polygon_body(polygon, 1); !status) return status.error();
        result.push_back(std::move(polygon));
      }
    }
    skip_space();
    if (pos_ != text_.size()) return fail("expected end of input");
    return result;
  }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_]))
      ++pos_;
  }

  // The letters at the current position, upper-cased; empty when there are none.
  std::string read_word() {
    std::string word;
    while (pos_ < text_.size() && is_letter(text_[pos_]))
      word += to_upper(text_[pos_++]);
    return word;
  }

  Error fail_at(const std::string& what, std::size_t offset) const {
    return make_error("WKT: " + what + " at offset " + std::to_string(offset));
  }
  Error fail(const std::string& what) const { return fail_at(what, pos_); }
  Error fail_found(const std::string& what, const std::string& word, std::size_t offset) const {
    if (word.empty()) {
      if (pos_ >= text_.size()) return fail_at(what + ", found the end of input", offset);
      return fail_at(what, offset);
    }
    const std::string shown =
        word.size() > kMaxQuotedWord ? word.substr(0, kMaxQuotedWord) + "..." : word;
    return fail_at(what + ", found '" + shown + "'", offset);
  }

  // After a geometry keyword: true for EMPTY, false after consuming '('.
  Result<bool> read_empty_or_open() {
    skip_space();
    const std::size_t word_at = pos_;
    const std::string word = read_word();
    if (word == "EMPTY") return true;
    if (word == "Z" || word == "M" || word == "ZM")
      return fail_at("Z and M coordinates are not supported (x y only)", word_at);
    if (!word.empty()) return fail_found("expected '(' or EMPTY", word, word_at);
    if (auto open = expect('(', "expected '(' or EMPTY"); !open) return open.error();
    return false;
  }

  Status expect(char c, const char* what) {
    skip_space();
    if (pos_ >= text_.size()) return fail(std::string(what) + ", found the end of input");
    if (text_[pos_] != c) return fail(what);
    ++pos_;
    return {};
  }

  // Reads ',' (true) or ')' (false).
  Result<bool> read_separator(const char* what_else) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == ',') {
      ++pos_;
      return true;
    }
    if (pos_ < text_.size() && text_[pos_] == ')') {
      ++pos_;
      return false;
    }
    std::string what = "expected ',' or ')'";
    if (pos_ >= text_.size()) return fail(what + ", found the end of input");
    if (what_else != nullptr && starts_number()) what += what_else;
    return fail(what);
  }

  bool starts_number() const {
    const char c = text_[pos_];
    return is_digit(c) || c == '+' || c == '-' || c == '.';
  }

  Result<double> read_number() {
    skip_space();
    const std::size_t start = pos_;
    std::size_t i = pos_;
    auto at = [&](std::size_t k) { return k < text_.size() ? text_[k] : '\0'; };
    if (at(i) == '+' || at(i) == '-') ++i;
    std::size_t digits = 0;
    while (is_digit(at(i))) {
      ++i;
      ++digits;
    }
    if (at(i) == '.') {
      ++i;
      while (is_digit(at(i))) {
        ++i;
        ++digits;
      }
    }
    if (digits == 0) {
      if (is_letter(at(i))) {
        pos_ = i;
        const std::string word = read_word();
        pos_ = start;
        return fail_found("expected a number (coordinates are finite decimals)", word, start);
      }
      pos_ = start;
      if (start >= text_.size()) return fail("expected a number, found the end of input");
      return fail("expected a number");
    }
    if (at(i) == 'e' || at(i) == 'E') {
      ++i;
      if (at(i) == '+' || at(i) == '-') ++i;
      if (!is_digit(at(i))) return fail_at("expected digits in the exponent", i);
      while (is_digit(at(i)))
        ++i;
    }
    // from_chars takes no leading '+'; it rounds the decimal correctly.
    const char* first = text_.data() + start + (text_[start] == '+' ? 1 : 0);
    const char* last = text_.data() + i;
    double value = 0;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error == std::errc::result_out_of_range || (error == std::errc() && !std::isfinite(value)))
      return fail_at("number out of the range of doubles", start);
    if (error != std::errc() || end != last) return fail_at("malformed number", start);
    pos_ = i;
    return value;
  }

  // '(' x y, x y, ... ')' with the closing point checked and dropped.
  Status read_ring(Ring& ring, std::size_t ring_number, std::size_t polygon_number) {
    skip_space();
    const std::size_t ring_at = pos_;
    if (auto open = expect('(', "expected '(' to start a ring"); !open) return open;
    for (bool more = true; more;) {
      auto x = read_number();
      if (!x) return x.error();
      auto y = read_number();
      if (!y) return y.error();
      ring.push_back({*x, *y});
      auto separator = read_separator(" (x y only: Z and M coordinates are not supported)");
      if (!separator) return separator.error();
      more = *separator;
    }
    const std::string name =
        "ring " + std::to_string(ring_number) + " of polygon " + std::to_string(polygon_number);
    if (ring.size() < 2 || ring.front() != ring.back())
      return fail_at(name + " is not closed (its last point differs from its first)", ring_at);
    ring.pop_back();
    // Three distinct points: one unlike the first, then one unlike both.
    std::size_t distinct = 1;
    Point2d second{};
    for (const Point2d& p : ring) {
      if (distinct == 1 && p != ring.front()) {
        second = p;
        distinct = 2;
      } else if (distinct == 2 && p != ring.front() && p != second) {
        distinct = 3;
        break;
      }
    }
    if (distinct < 3) return fail_at(name + " has fewer than 3 distinct points", ring_at);
    return {};
  }

  // The rings of one polygon, after its '('.
  Status read_polygon_body(Polygon& polygon, std::size_t polygon_number) {
    std::size_t ring_number = 1;
    for (bool more = true; more; ++ring_number) {
      Ring ring;
      if (auto status = read_ring(ring, ring_number, polygon_number); !status) return status;
      if (ring_number == 1)
        polygon.shell = std::move(ring);
      else
        polygon.holes.push_back(std::move(ring));
      auto separator = read_separator(nullptr);
      if (!separator) return separator.error();
      more = *separator;
    }
    return {};
  }

  // The polygons of a multipolygon, after its '('; EMPTY members are skipped.
  Status read_multipolygon_body(MultiPolygon& result) {
    std::size_t polygon_number = 1;
    for (bool more = true; more; ++polygon_number) {
      skip_space();
      const std::size_t word_at = pos_;
      const std::string word = read_word();
      if (word != "EMPTY") {
        if (!word.empty()) return fail_found("expected '(' or EMPTY", word, word_at);
        if (auto open = expect('(', "expected '(' to start a polygon"); !open) return open;
        Polygon polygon;
        if (auto status = read_polygon_body(polygon, polygon_number); !status) return status;
        result.push_back(std::move(polygon));
      }
      auto separator = read_separator(nullptr);
      if (!separator) return separator.error();
      more = *separator;
    }
    return {};
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

void append_number(std::string& out, double value) {
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out.append(buffer, std::size_t(n));
}

void append_ring(std::string& out, const Ring& ring) {
  out += '(';
  for (std::size_t k = 0; k <= ring.size(); ++k) {
    const Point2d& p = ring[k % ring.size()];
    if (k > 0) out += ", ";
    append_number(out, p.x);
    out += ' ';
    append_number(out, p.y);
  }
  out += ')';
}

void append_polygon(std::string& out, const Polygon& polygon) {
  out += '(';
  append_ring(out, polygon.shell);
  for (const Ring& hole : polygon.holes) {
    if (hole.empty()) continue;
    out += ", ";
    append_ring(out, hole);
  }
  out += ')';
}

}  // namespace

Result<MultiPolygon> parse_wkt(std::string_view text) {
  return Reader(text).read();
}

std::string to_wkt(const MultiPolygon& polygons) {
  std::size_t written = 0;
  for (const Polygon& polygon : polygons)
    written += polygon.shell.empty() ? 0 : 1;
  if (written == 0) return "POLYGON EMPTY";
  std::string out;
  if (written == 1) {
    out = "POLYGON ";
    for (const Polygon& polygon : polygons)
      if (!polygon.shell.empty()) append_polygon(out, polygon);
    return out;
  }
  out = "MULTIPOLYGON (";
  bool first = true;
  for (const Polygon& polygon : polygons) {
    if (polygon.shell.empty()) continue;
    if (!first) out += ", ";
    first = false;
    append_polygon(out, polygon);
  }
  out += ')';
  return out;
}

}  // namespace rastrum::geometry
