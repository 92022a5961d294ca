// PNG files through libspng. Files store rows top to bottom, so row H-1-j of the file is
// row j of the image: the only place rows are flipped.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::io {

// Which row filter the encoder tries. Filters rarely pay for packed (1, 2, 4-bit) or
// indexed rows, and choosing one per row costs more than the deflate of the row itself.
enum class PngFilter {
  automatic,  // none for indexed and sub-byte grey rows, adaptive for the rest
  none,       // every row unfiltered
  adaptive,   // per row, the filter libspng's heuristic picks among all five
};

// The compression level that adapts to the rows: zlib level 3 for indexed and sub-byte grey
// rows (on a dithered 4096 x 4096 one-bit image it deflates about three times faster than
// level 6 for a file under 1% larger), level 6 for the rest.
inline constexpr int kPngAutomaticLevel = -1;

// How zlib looks for repeats. Error-diffused pictures have almost none: for them run-length
// matching is as small as the default search and about three times quicker (a 4096 x 4096
// Floyd-Steinberg picture at 1 bit: 1.64 MB either way, 34 ms against 109 ms at level 3),
// while tiled patterns (ordered dithering, halftone cells) and flat palette images need the
// default search to stay small.
enum class PngStrategy {
  default_search,  // zlib's Z_DEFAULT_STRATEGY
  run_length,      // Z_RLE: matches at distance 1 only
};

struct PngEncodeOptions {
  int compression_level = kPngAutomaticLevel;  // or a zlib level, 0 (stored) .. 9 (smallest)
  PngFilter filter = PngFilter::automatic;
  PngStrategy strategy = PngStrategy::default_search;
  // The quickest useful settings: zlib level 1, no filtering.
  static PngEncodeOptions fastest() { return {1, PngFilter::none, PngStrategy::default_search}; }
};

enum class PngColorType { gray, gray_alpha, rgb, rgba, indexed };
// "gray", "gray-alpha", "rgb", "rgba", "indexed".
const char* png_color_type_name(PngColorType type);

struct PngInfo {
  int width = 0, height = 0;
  PngColorType color_type = PngColorType::rgba;
  int bit_depth = 8;
};

// The header of a PNG file, validated (signature, IHDR fields and CRC, at most
// kMaxImageSide per side); the image data is not read.
Result<PngInfo> read_png_info(std::span<const std::uint8_t> bytes);

// 8-bit RGBA PNG bytes of the image.
Result<std::vector<std::uint8_t>> encode_png(const Image& image);
Result<std::vector<std::uint8_t>> encode_png(const Image& image, const PngEncodeOptions& options);
// Decodes any PNG that libspng reads (converted to 8-bit RGBA); refuses images larger
// than kMaxImageSide per side before decoding them. A file cut short anywhere, even inside
// its IEND chunk, is an error.
Result<Image> decode_png(std::span<const std::uint8_t> bytes);

// Grey files (colour type 0, bit depth 1, 2, 4, 8 or 16) without a tRNS chunk, read
// without a detour through RGBA: a sample s of depth d < 16 becomes s * 255 / (2^d - 1)
// (exact), a 16-bit sample round(s * 255 / 65535). Any other file is refused with an error
// naming its colour type.
Result<GrayImage> decode_png_gray(std::span<const std::uint8_t> bytes);

// A grey PNG of bit depth 1, 2, 4 or 8. Below 8 bits every value must be one of the
// depth's levels, a multiple of 255 / (2^depth - 1); the error names the first pixel
// (i, j) that is not.
Result<std::vector<std::uint8_t>> encode_png_gray(const GrayImage& image, int bit_depth = 8);
Result<std::vector<std::uint8_t>> encode_png_gray(const GrayImage& image, int bit_depth,
                                                  const PngEncodeOptions& options);

// An indexed PNG: each pixel of `indices` is an entry of `palette` (1..256 colours). The
// file's bit depth is the smallest of 1, 2, 4, 8 that holds palette.size() - 1; a tRNS
// chunk is written only when some entry has alpha below 255. The error names the first
// pixel whose index is not below palette.size().
Result<std::vector<std::uint8_t>> encode_png_indexed(const GrayImage& indices,
                                                     std::span<const Rgba8> palette);
Result<std::vector<std::uint8_t>> encode_png_indexed(const GrayImage& indices,
                                                     std::span<const Rgba8> palette,
                                                     const PngEncodeOptions& options);

// Reads a whole file ("-" is standard input).
Result<std::vector<std::uint8_t>> read_file(const std::string& path);
// Writes a file atomically: the bytes go to a temporary file beside it, which then
// replaces the target, so a failure never leaves a half-written or truncated file.
// "-" is standard output.
Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);

Status write_png(const Image& image, const std::string& path);
Result<Image> read_png(const std::string& path);

}  // namespace rastrum::io
