#include "scene/suggest_p.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rastrum::scene::detail {
namespace {

TEST(SceneSuggest, EditDistance) {
  EXPECT_EQ(edit_distance("color", "color", 3), 0u);
  EXPECT_EQ(edit_distance("colour", "color", 3), 1u);
  EXPECT_EQ(edit_distance("Color", "color", 3), 0u);  // case does not count
  EXPECT_EQ(edit_distance("form", "from", 3), 1u);    // a transposition is one edit
  EXPECT_EQ(edit_distance("", "abc", 5), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting", 5), 3u);
  // Past the limit the exact value does not matter, only that it is past.
  EXPECT_GT(edit_distance("kitten", "sitting", 2), 2u);
  EXPECT_GT(edit_distance(std::string(100000, 'a'), "a", 2), 2u);
}

TEST(SceneSuggest, ClosestMatch) {
  EXPECT_EQ(closest_match("colour", {"type", "color", "points"}), "color");
  EXPECT_EQ(closest_match("fill-rule", {"fill_rule", "color"}), "fill_rule");
  EXPECT_EQ(closest_match("tpye", {"type", "to"}), "type");
  EXPECT_EQ(closest_match("x", {"type", "to"}), std::nullopt);
  EXPECT_EQ(closest_match("background", {"width", "height"}), std::nullopt);
  // Short words get at most one edit: "ab" is not a typo of "to".
  EXPECT_EQ(closest_match("ab", {"to"}), std::nullopt);
  EXPECT_EQ(closest_match("t0", {"to"}), "to");
}

}  // namespace
}  // namespace rastrum::scene::detail
