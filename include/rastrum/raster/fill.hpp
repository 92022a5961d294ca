// Seed fills (course notes, "boundary fill" and "flood fill"): from a seed pixel, recolour
// a connected region of the image.
//
// - flood_fill: the region is the pixels that have exactly the seed pixel's RGBA.
// - boundary_fill: the region is the pixels whose RGBA differs from the boundary colour.
//
// Connectivity: under `four`, a pixel's neighbours are the pixels left, right, below and
// above it; under `eight`, the four diagonal ones as well. A region that is closed under
// one connectivity needs a boundary that is closed under the other: an 8-connected fill
// escapes through a boundary drawn with diagonal steps (a 4-connected fill does not), and
// a 4-connected fill is stopped by such a boundary.
//
// Writing: every pixel of the region is written exactly once, by put_pixel (opaque colours
// replace, others blend "source over" onto the pixel's colour before the fill). A fill
// colour equal to the region's colour or to the boundary colour is allowed: the fill
// tracks what it has visited and neither loops nor blends twice.
//
// The fill works by horizontal spans (scanline seed fill): no recursion, and the work list
// holds spans, never pixels. Its length is bounded by the number of spans of the region,
// and the visited mask, when one is needed, by one bit per pixel of the limit rectangle.
// Memory exhaustion is reported as an error.
#pragma once

#include <cstdint>

#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::raster {

enum class Connectivity { four = 4, eight = 8 };

struct FillStats {
  std::uint64_t pixels = 0;  // pixels of the region (each written once)
  std::uint64_t spans = 0;   // maximal horizontal runs of the region
  // Largest number of spans waiting in the work list at one time.
  std::uint64_t peak_pending = 0;
  // Whether a visited mask was needed (the written colour could not tell filled pixels
  // from unfilled ones: translucent boundary fills, fill colour equal to the old one).
  bool used_visited_mask = false;
};

// Recolours the connected region (under `connectivity`) of pixels whose RGBA equals the seed
// pixel's, starting at `seed`, restricted to `limit`: pixels outside it are neither read as
// part of the region nor written. The limit is clipped to the image; the default is the
// whole image. Fails, changing nothing, when the seed lies outside the image or the limit.
Status flood_fill(Image& image, Point2i seed, Rgba8 color, Connectivity connectivity,
                  FillStats* stats = nullptr);
Status flood_fill(Image& image, Point2i seed, Rgba8 color, Connectivity connectivity,
                  PixelRect limit, FillStats* stats = nullptr);

// Fills from the seed the connected region of pixels whose RGBA differs from `boundary`,
// restricted to `limit` as flood_fill is. A seed that has the boundary colour fills nothing
// (that is not an error).
Status boundary_fill(Image& image, Point2i seed, Rgba8 boundary, Rgba8 color,
                     Connectivity connectivity, FillStats* stats = nullptr);
Status boundary_fill(Image& image, Point2i seed, Rgba8 boundary, Rgba8 color,
                     Connectivity connectivity, PixelRect limit, FillStats* stats = nullptr);

}  // namespace rastrum::raster
