// Well-known text (WKT) for polygons: the reader and writer behind `rastrum clip`.
//
// Accepted: `POLYGON`, `MULTIPOLYGON` and their `EMPTY` forms, keywords in any case, any
// ASCII white space between tokens. Rings must be closed (first point equal to the last)
// and have at least 3 distinct points; they come back without the closing point. Numbers
// are WKT numbers (sign, decimals, exponent) parsed exactly, and must be finite doubles.
// Z and M coordinates are refused: the clippers work on the plane. See docs/wkt.md.
#pragma once

#include <string>
#include <string_view>

#include "rastrum/core/result.hpp"
#include "rastrum/geometry/polygon2.hpp"

namespace rastrum::geometry {

// Errors read "WKT: <what was expected or wrong> at offset N" (N counts bytes from 0).
Result<MultiPolygon> parse_wkt(std::string_view text);

// `POLYGON EMPTY` for no polygon, `POLYGON ((...))` for one, `MULTIPOLYGON (((...)), ...)`
// for several. Each ring is closed by repeating its first point; coordinates are printed
// with %.17g, so parse_wkt(to_wkt(p)) == p for any finite coordinates.
std::string to_wkt(const MultiPolygon& polygons);

}  // namespace rastrum::geometry
