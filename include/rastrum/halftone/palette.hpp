// Colour indexing: an image stored as indices into a table of at most 256 colours (the
// notes' "colour indexing"). A palette is read from text or chosen from an image (median
// cut, then k-means); an image is mapped to it by nearest colour, by error diffusion with
// a vector error, or by ordered dithering. The indices and the palette are what
// io::encode_png_indexed writes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"

namespace rastrum::halftone {

inline constexpr int kMaxPaletteColors = 256;

// One colour per line, "#rrggbb" or "#rrggbbaa" (hex digits in either case; without aa the
// colour is opaque). Spaces and tabs around a colour are ignored, and so is everything from
// ';' to the end of a line (a comment); blank lines are skipped. 1..256 colours. Errors
// name the line, counted from 1.
Result<std::vector<Rgba8>> parse_palette(std::string_view text);
// The text form parse_palette reads: "#rrggbb" lines, "#rrggbbaa" for colours not opaque.
std::string format_palette(std::span<const Rgba8> palette);

// How near two colours are. Only r, g, b count; alpha is never compared.
enum class PaletteMetric {
  srgb,          // squared Euclidean distance between the 8-bit codes
  linear_light,  // the same between 16-bit linear-light values, round(65535 * decode(v / 255))
};

// Nearest palette entry of any colour, ties to the lowest index. A 32 x 32 x 32 grid of
// cells over the colour cube keeps, per cell, the entries that can be nearest to some colour
// of the cell (an entry whose least distance to the cell exceeds the least largest distance
// of another entry never is), so a look-up compares a few entries, exactly.
class PaletteMatcher {
 public:
  PaletteMatcher() = default;
  // Fails unless the palette has 1..256 entries.
  static Result<PaletteMatcher> create(std::span<const Rgba8> palette,
                                       PaletteMetric metric = PaletteMetric::srgb);

  int nearest(std::uint8_t r, std::uint8_t g, std::uint8_t b) const;
  int nearest(Rgba8 c) const { return nearest(c.r, c.g, c.b); }
  // The reference: every entry compared.
  int nearest_exhaustive(Rgba8 c) const;
  // The metric's distance between two colours.
  std::int64_t distance(Rgba8 a, Rgba8 b) const;

  std::span<const Rgba8> palette() const { return palette_; }
  PaletteMetric metric() const { return metric_; }

 private:
  std::vector<Rgba8> palette_;
  PaletteMetric metric_ = PaletteMetric::srgb;
  std::vector<std::int32_t> coords_;        // three metric coordinates per entry
  std::vector<std::uint32_t> cell_begin_;   // candidates of cell c: [begin[c], begin[c + 1])
  std::vector<std::uint8_t> cell_entries_;  // entry indices, ascending within a cell
};

struct PaletteOptions {
  int kmeans_iterations = 16;  // Lloyd iterations after median cut; 0 keeps median cut's colours
  PaletteMetric metric = PaletteMetric::srgb;  // distance for the k-means assignments
};

// A palette of exactly min(colors, number of distinct colours) different opaque colours for
// the image (alpha is ignored), sorted by (r, g, b); colors in 1..256. With no more distinct
// colours than asked for, those colours. Otherwise median cut on the exact 24-bit
// histogram: while there are fewer boxes than colours, the box with the largest longest
// side times pixel count is split at the pixel-weighted median of that side; each box gives
// its pixel-weighted mean. Lloyd iterations on the histogram follow (each colour to its
// nearest entry, each entry to the mean of its colours, in the metric's coordinates), until
// no assignment changes or the iterations run out; the palette of least total error seen,
// the median-cut one included, is returned. Entries that round onto another are replaced by
// the nearest image colour not yet in the palette. Deterministic.
Result<std::vector<Rgba8>> choose_palette(const Image& image, int colors,
                                          const PaletteOptions& options = {});

// Every pixel to the index of its nearest palette entry (1..256 entries).
Result<GrayImage> quantize(const Image& image, std::span<const Rgba8> palette,
                           PaletteMetric metric = PaletteMetric::srgb);

struct PaletteDiffusionOptions {
  bool serpentine = false;                     // every other row right to left, taps mirrored
  PaletteMetric metric = PaletteMetric::srgb;  // also the space the error is measured in
};

// Error diffusion against a palette. Rows are visited top to bottom as displayed; each pixel's
// colour plus the error handed to it, clamped to the colour cube per channel, is rounded to
// the nearest 8-bit colour and matched; the difference between the clamped colour and the
// chosen entry (a vector, per channel, in the metric's coordinates) goes to the unvisited
// neighbours in the kernel's proportions. Error pushed past the edges is lost.
Result<GrayImage> quantize_diffused(const Image& image, std::span<const Rgba8> palette,
                                    const DiffusionKernel& kernel,
                                    const PaletteDiffusionOptions& options = {});

// Ordered dithering against a palette: pixel (i, j) moves all three channels by
// ((rank + 1/2) / N - 1/2) * s, rank the map's entry at (i mod w, j mod h), N = w * h, then
// takes the nearest entry. The spread s is the palette's mean distance (Euclidean, in 8-bit
// codes) from an entry to its nearest other entry, divided by sqrt(3): for evenly spaced
// greys it is the step between two levels, so a grey palette dithers like ordered_dither.
Result<GrayImage> quantize_ordered(const Image& image, std::span<const Rgba8> palette,
                                   const ThresholdMap& map,
                                   PaletteMetric metric = PaletteMetric::srgb);

// The image the indices stand for: pixel (i, j) is palette[indices(i, j)]. Fails when an
// index is not below palette.size(), naming the pixel.
Result<Image> apply_palette(const GrayImage& indices, std::span<const Rgba8> palette);

}  // namespace rastrum::halftone
