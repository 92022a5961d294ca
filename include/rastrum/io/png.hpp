// PNG files through libspng. Files store rows top to bottom, so row H-1-j of the file is
// row j of the image: the only place rows are flipped.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::io {

// 8-bit RGBA PNG bytes of the image.
Result<std::vector<std::uint8_t>> encode_png(const Image& image);
// Decodes any PNG that libspng reads (converted to 8-bit RGBA); refuses images larger
// than kMaxImageSide per side before decoding them.
Result<Image> decode_png(std::span<const std::uint8_t> bytes);

// Reads a whole file ("-" is standard input).
Result<std::vector<std::uint8_t>> read_file(const std::string& path);
// Writes a file atomically: the bytes go to a temporary file beside it, which then
// replaces the target, so a failure never leaves a half-written or truncated file.
// "-" is standard output.
Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);

Status write_png(const Image& image, const std::string& path);
Result<Image> read_png(const std::string& path);

}  // namespace rastrum::io
