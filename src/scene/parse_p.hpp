// The loader's readers of single JSON values, defined in parse.cpp and shared with the
// 3D part of the loader. Every reader names the place of a bad value in its message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "rastrum/core/color.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::scene::parse_detail {

using json = nlohmann::json;
using Keys = std::initializer_list<std::string_view>;

// A string as a JSON literal, for messages.
std::string quote(std::string_view s);
// A short rendering of a value for "got ...".
std::string describe(const json& v);
// path.key (or path["odd key"]) and path[i].
std::string join(std::string_view path, std::string_view key);
std::string index(std::string_view path, std::size_t i);
// "path: message", and "path: expected WHAT, got VALUE".
Error fail(std::string_view path, std::string_view message);
Error expected(std::string_view path, std::string_view what, const json& got);
// "a", "b" CONJUNCTION "c".
std::string list_names(Keys names, std::string_view conjunction);
// Unknown keys are errors, with a did-you-mean hint or the list of keys of `owner`.
Status check_keys(const json& object, std::string_view path, Keys allowed, std::string_view owner);
const json* find(const json& object, std::string_view key);
Result<const json*> require(const json& object, std::string_view path, std::string_view key);
// An integer in [lo, hi]; whole reals (3.0) count.
Result<std::int64_t> get_integer(const json& v, std::string_view path, std::int64_t lo,
                                 std::int64_t hi);
Result<double> get_finite(const json& v, std::string_view path);
// The position in `names` of the string `v`, with a did-you-mean hint when it is unknown.
Result<std::size_t> get_choice(const json& v, std::string_view path, std::string_view what,
                               Keys names);
Result<bool> get_bool(const json& v, std::string_view path);
// "#rrggbb", "#rrggbbaa", [r, g, b] or [r, g, b, a] with integers 0..255.
Result<Rgba8> get_color(const json& v, std::string_view path);

}  // namespace rastrum::scene::parse_detail
