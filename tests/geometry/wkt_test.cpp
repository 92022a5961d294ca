// The WKT reader and writer: what is accepted, every error, round trips over random
// polygons, and GEOS's WKT reader as an independent reader of what we write.
#define GEOS_USE_ONLY_R_API
#include "rastrum/geometry/wkt.hpp"

#include <geos_c.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "support/splitmix.hpp"

namespace rastrum::geometry {
namespace {

using test_support::Rng;

Ring ring_of(Rng& rng, bool wild) {
  Ring ring;
  const std::size_t n = 3 + rng.below(8);
  while (ring.size() < n) {
    const Point2d p = wild ? Point2d{rng.any_finite(), rng.any_finite()}
                           : Point2d{rng.unit() * 200 - 100, rng.unit() * 200 - 100};
    // Unlike the first and the previous point: the first three are distinct, and the
    // ring is not closed twice.
    if (ring.empty() || (p != ring.front() && p != ring.back())) ring.push_back(p);
  }
  return ring;
}

MultiPolygon random_multipolygon(Rng& rng, bool wild) {
  MultiPolygon polygons(rng.below(4));
  for (Polygon& polygon : polygons) {
    polygon.shell = ring_of(rng, wild);
    polygon.holes.resize(rng.below(3));
    for (Ring& hole : polygon.holes)
      hole = ring_of(rng, wild);
  }
  return polygons;
}

std::string parse_error(const std::string& text) {
  auto parsed = parse_wkt(text);
  EXPECT_FALSE(parsed.ok()) << text;
  return parsed ? std::string() : parsed.error().message;
}

TEST(Wkt, ReadsAPolygonWithoutItsClosingPoint) {
  auto parsed = parse_wkt("POLYGON ((0 0, 4 0, 4 3, 0 0))");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  ASSERT_EQ(parsed->size(), 1u);
  EXPECT_EQ((*parsed)[0].shell, (Ring{{0, 0}, {4, 0}, {4, 3}}));
  EXPECT_TRUE((*parsed)[0].holes.empty());
}

TEST(Wkt, KeywordsInAnyCaseAndAnyWhiteSpace) {
  auto parsed = parse_wkt(" \t\r\npolygon\n(\t(0 0,1 0 ,\f1 1,\v0 0 ) )\n ");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ((*parsed)[0].shell, (Ring{{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_TRUE(parse_wkt("MuLtIpOlYgOn(((0 0,1 0,1 1,0 0)))").ok());
  EXPECT_TRUE(parse_wkt("polygon((0 0,1 0,1 1,0 0))").ok());
}

TEST(Wkt, HolesAndSeveralPolygons) {
  auto parsed = parse_wkt(
      "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 1 2, 2 2, 1 1)), EMPTY, "
      "((20 0, 30 0, 30 10, 20 0)))");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[0].shell.size(), 4u);
  ASSERT_EQ((*parsed)[0].holes.size(), 1u);
  EXPECT_EQ((*parsed)[0].holes[0], (Ring{{1, 1}, {1, 2}, {2, 2}}));
  EXPECT_EQ((*parsed)[1].shell, (Ring{{20, 0}, {30, 0}, {30, 10}}));
}

TEST(Wkt, EmptyForms) {
  for (const char* text :
       {"POLYGON EMPTY", "MULTIPOLYGON EMPTY", " polygon  empty ", "MULTIPOLYGON (EMPTY, EMPTY)"}) {
    auto parsed = parse_wkt(text);
    ASSERT_TRUE(parsed.ok()) << text << ": " << parsed.error().message;
    EXPECT_TRUE(parsed->empty()) << text;
  }
}

TEST(Wkt, NumbersAreReadExactly) {
  auto parsed = parse_wkt(
      "POLYGON ((+1.5e+2 -.5, 5. 1E-3, 0.1 -0, 2.2250738585072014e-308 4.9e-324, "
      "1.5e2 -0.5))");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  const Ring& ring = (*parsed)[0].shell;
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring[0], (Point2d{150, -0.5}));
  EXPECT_EQ(ring[1], (Point2d{5, 0.001}));
  EXPECT_EQ(ring[2].x, 0.1);
  EXPECT_TRUE(std::signbit(ring[2].y));
  EXPECT_EQ(ring[3].x, 0x1p-1022);
  EXPECT_EQ(ring[3].y, 0x1p-1074);
  // A decimal with more digits than a double holds is rounded to nearest, once.
  auto long_digits = parse_wkt(
      "POLYGON ((0.1000000000000000055511151231257827021181583404541015625 0, 1 0, 1 1, "
      "0.1000000000000000055511151231257827021181583404541015625 0))");
  ASSERT_TRUE(long_digits.ok());
  EXPECT_EQ((*long_digits)[0].shell[0].x, 0.1);
}

TEST(Wkt, WritesTheThreeForms) {
  EXPECT_EQ(to_wkt({}), "POLYGON EMPTY");
  const Polygon triangle{{{0, 0}, {4, 0}, {4, 3}}, {}};
  EXPECT_EQ(to_wkt({triangle}), "POLYGON ((0 0, 4 0, 4 3, 0 0))");
  const Polygon holed{{{0, 0}, {10, 0}, {0, 10}}, {{{1, 1}, {1, 2}, {2, 1}}}};
  EXPECT_EQ(to_wkt({triangle, holed}),
            "MULTIPOLYGON (((0 0, 4 0, 4 3, 0 0)), ((0 0, 10 0, 0 10, 0 0), (1 1, 1 2, 2 1, 1 "
            "1)))");
  EXPECT_EQ(to_wkt({Polygon{{{0.1, -0.0}, {1e300, 5e-324}, {-2.5, 3}}, {}}}),
            "POLYGON ((0.10000000000000001 -0, 1.0000000000000001e+300 4.9406564584124654e-324, "
            "-2.5 3, 0.10000000000000001 -0))");
  // Polygons without a shell have nothing to write.
  EXPECT_EQ(to_wkt({Polygon{}, triangle}), "POLYGON ((0 0, 4 0, 4 3, 0 0))");
}

TEST(Wkt, RoundTripsRandomPolygonsExactly) {
  Rng rng{12345};
  for (int trial = 0; trial < 3000; ++trial) {
    const MultiPolygon polygons = random_multipolygon(rng, trial % 2 == 1);
    const std::string text = to_wkt(polygons);
    auto parsed = parse_wkt(text);
    ASSERT_TRUE(parsed.ok()) << text << ": " << parsed.error().message;
    ASSERT_EQ(*parsed, polygons) << text;
    // Bit for bit, signed zeros included.
    for (std::size_t p = 0; p < polygons.size(); ++p)
      for (std::size_t k = 0; k < polygons[p].shell.size(); ++k) {
        ASSERT_EQ(std::signbit((*parsed)[p].shell[k].x), std::signbit(polygons[p].shell[k].x));
        ASSERT_EQ(std::signbit((*parsed)[p].shell[k].y), std::signbit(polygons[p].shell[k].y));
      }
    EXPECT_EQ(to_wkt(*parsed), text);
  }
}

TEST(Wkt, EveryErrorNamesWhatWasExpectedAndWhere) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "WKT: expected POLYGON or MULTIPOLYGON, found the end of input at offset 0"},
      {"  ", "WKT: expected POLYGON or MULTIPOLYGON, found the end of input at offset 2"},
      {"POINT (1 2)", "WKT: expected POLYGON or MULTIPOLYGON, found 'POINT' at offset 0"},
      {"(0 0)", "WKT: expected POLYGON or MULTIPOLYGON at offset 0"},
      {"POLYGONS ((0 0, 1 0, 1 1, 0 0))",
       "WKT: expected POLYGON or MULTIPOLYGON, found 'POLYGONS' at offset 0"},
      {"GEOMETRYCOLLECTIONGEOMETRYCOLLECTION EMPTY",
       "WKT: expected POLYGON or MULTIPOLYGON, found 'GEOMETRYCOLLECTIONGEOMET...' at offset 0"},
      {"POLYGON", "WKT: expected '(' or EMPTY, found the end of input at offset 7"},
      {"POLYGON FULL", "WKT: expected '(' or EMPTY, found 'FULL' at offset 8"},
      {"POLYGON [", "WKT: expected '(' or EMPTY at offset 8"},
      {"POLYGON Z ((0 0 0, 1 0 0, 1 1 0, 0 0 0))",
       "WKT: Z and M coordinates are not supported (x y only) at offset 8"},
      {"POLYGON ZM EMPTY", "WKT: Z and M coordinates are not supported (x y only) at offset 8"},
      {"MULTIPOLYGON M EMPTY",
       "WKT: Z and M coordinates are not supported (x y only) at offset 13"},
      {"POLYGON ((0 0 0, 1 0 0, 1 1 0, 0 0 0))",
       "WKT: expected ',' or ')' (x y only: Z and M coordinates are not supported) at offset 14"},
      {"POLYGON (0 0, 1 0, 1 1, 0 0)", "WKT: expected '(' to start a ring at offset 9"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0)",
       "WKT: expected ',' or ')', found the end of input at "
       "offset 29"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0)) x", "WKT: expected end of input at offset 31"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0));", "WKT: expected end of input at offset 30"},
      {"POLYGON ((0 0; 1 0, 1 1, 0 0))", "WKT: expected ',' or ')' at offset 13"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 0) (0 0, 1 0, 1 1, 0 0))",
       "WKT: expected ',' or ')' at offset 30"},
      {"POLYGON ((0 0, 1, 1 1, 0 0))", "WKT: expected a number at offset 16"},
      {"POLYGON ((0 0, 1 0, 1 1, 0", "WKT: expected a number, found the end of input at offset 26"},
      {"POLYGON ((nan 0, 1 0, 1 1, nan 0))",
       "WKT: expected a number (coordinates are finite decimals), found 'NAN' at offset 10"},
      {"POLYGON ((0 0, -inf 0, 1 1, 0 0))",
       "WKT: expected a number (coordinates are finite decimals), found 'INF' at offset 15"},
      {"POLYGON ((0x10 0, 1 0, 1 1, 0 0))",
       "WKT: expected a number (coordinates are finite decimals), found 'X' at offset 11"},
      {"POLYGON ((- 0, 1 0, 1 1, 0 0))", "WKT: expected a number at offset 10"},
      {"POLYGON ((1e 0, 1 0, 1 1, 0 0))", "WKT: expected digits in the exponent at offset 12"},
      {"POLYGON ((1e+ 0, 1 0, 1 1, 0 0))", "WKT: expected digits in the exponent at offset 13"},
      {"POLYGON ((1e400 0, 1 0, 1 1, 0 0))",
       "WKT: number out of the range of doubles at offset 10"},
      {"POLYGON ((0 -1e-400, 1 0, 1 1, 0 0))",
       "WKT: number out of the range of doubles at offset 12"},
      {"POLYGON ((0 0, 1 0, 1 1, 0 1))",
       "WKT: ring 1 of polygon 1 is not closed (its last point differs from its first) at "
       "offset 9"},
      {"POLYGON ((0 0))",
       "WKT: ring 1 of polygon 1 is not closed (its last point differs from its first) at "
       "offset 9"},
      {"POLYGON ((0 0, 0 0))",
       "WKT: ring 1 of polygon 1 has fewer than 3 distinct points at "
       "offset 9"},
      {"POLYGON ((0 0, 1 0, 0 0, 1 0, 0 0))",
       "WKT: ring 1 of polygon 1 has fewer than 3 distinct points at offset 9"},
      {"POLYGON ((0 0, 4 0, 4 4, 0 0), (1 1, 2 1, 2 2, 1 2))",
       "WKT: ring 2 of polygon 1 is not closed (its last point differs from its first) at "
       "offset 31"},
      {"MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)), ((5 5, 6 5, 5 5)))",
       "WKT: ring 1 of polygon 2 has fewer than 3 distinct points at offset 39"},
      {"MULTIPOLYGON ((0 0, 1 0, 1 1, 0 0))", "WKT: expected '(' to start a ring at offset 15"},
      {"MULTIPOLYGON (POLYGON ((0 0, 1 0, 1 1, 0 0)))",
       "WKT: expected '(' or EMPTY, found 'POLYGON' at offset 14"},
      {"MULTIPOLYGON (((0 0, 1 0, 1 1, 0 0)),)",
       "WKT: expected '(' to start a polygon at offset 37"},
      {"POLYGON (EMPTY)", "WKT: expected '(' to start a ring at offset 9"},
      {"POLYGON ()", "WKT: expected '(' to start a ring at offset 9"},
  };
  for (const auto& [text, message] : cases) {
    EXPECT_EQ(parse_error(text), message) << text;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

TEST(Wkt, AnyPrefixOfValidTextIsAnErrorNotACrash) {
  const std::string text =
      "MULTIPOLYGON (((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 1 2, 2 2, 1 1)), EMPTY, "
      "((20 0, 30 0, 30 10, 20 0)))";
  for (std::size_t n = 0; n < text.size(); ++n) {
    auto parsed = parse_wkt(text.substr(0, n));
    EXPECT_FALSE(parsed.ok()) << n;
  }
  EXPECT_TRUE(parse_wkt(text).ok());
}

// GEOS's WKT reader parses what we write to the same coordinates, bit for bit.
TEST(Wkt, GeosReadsWhatWeWriteToTheSameCoordinates) {
  GEOSContextHandle_t geos = GEOS_init_r();
  GEOSWKTReader* reader = GEOSWKTReader_create_r(geos);
  Rng rng{777};
  auto same_ring = [&](const GEOSGeometry* ring, const Ring& ours) {
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(geos, ring);
    unsigned int size = 0;
    ASSERT_TRUE(GEOSCoordSeq_getSize_r(geos, seq, &size));
    ASSERT_EQ(size, ours.size() + 1);
    for (unsigned int k = 0; k < size; ++k) {
      double x = 0, y = 0;
      ASSERT_TRUE(GEOSCoordSeq_getXY_r(geos, seq, k, &x, &y));
      ASSERT_EQ(x, ours[k % ours.size()].x);
      ASSERT_EQ(y, ours[k % ours.size()].y);
    }
  };
  for (int trial = 0; trial < 500; ++trial) {
    const MultiPolygon polygons = random_multipolygon(rng, trial % 2 == 1);
    const std::string text = to_wkt(polygons);
    GEOSGeometry* geometry = GEOSWKTReader_read_r(geos, reader, text.c_str());
    ASSERT_NE(geometry, nullptr) << text;
    const int count = GEOSGetNumGeometries_r(geos, geometry);
    if (polygons.empty()) {
      EXPECT_TRUE(GEOSisEmpty_r(geos, geometry));
    } else {
      ASSERT_EQ(std::size_t(count), polygons.size());
      for (int p = 0; p < count; ++p) {
        const GEOSGeometry* polygon = GEOSGetGeometryN_r(geos, geometry, p);
        same_ring(GEOSGetExteriorRing_r(geos, polygon), polygons[std::size_t(p)].shell);
        ASSERT_EQ(std::size_t(GEOSGetNumInteriorRings_r(geos, polygon)),
                  polygons[std::size_t(p)].holes.size());
        for (std::size_t h = 0; h < polygons[std::size_t(p)].holes.size(); ++h)
          same_ring(GEOSGetInteriorRingN_r(geos, polygon, int(h)),
                    polygons[std::size_t(p)].holes[h]);
      }
    }
    GEOSGeom_destroy_r(geos, geometry);
  }
  GEOSWKTReader_destroy_r(geos, reader);
  GEOS_finish_r(geos);
}

}  // namespace
}  // namespace rastrum::geometry
