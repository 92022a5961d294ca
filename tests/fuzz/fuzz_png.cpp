// libFuzzer target for the PNG readers: any bytes give an image or an error, never a crash,
// a sanitizer report or a hang. Each input is tried twice, as given and with the CRC of every
// whole chunk recomputed, so that mutations reach the chunk parsers and the inflater instead
// of stopping at the checksum. What decodes must agree between the readers: the header
// matches the image, a grey image equals the RGBA reading of the same file, and re-encoding
// it gives it back.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <zlib.h>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/io/png.hpp"

namespace {

using namespace rastrum;

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size) {
  return std::uint32_t(::crc32(::crc32(0L, Z_NULL, 0), data, uInt(size)));
}

// The same bytes with the CRC of every chunk that lies wholly inside them rewritten.
std::vector<std::uint8_t> with_fixed_crcs(std::span<const std::uint8_t> bytes) {
  std::vector<std::uint8_t> out(bytes.begin(), bytes.end());
  std::size_t at = 8;
  while (out.size() >= at + 12) {
    const std::size_t length = std::size_t(out[at]) << 24 | std::size_t(out[at + 1]) << 16 |
                               std::size_t(out[at + 2]) << 8 | out[at + 3];
    if (length > out.size() - at - 12) break;
    const std::uint32_t crc = crc32_of(out.data() + at + 4, length + 4);
    for (int k = 0; k < 4; ++k)
      out[at + 8 + length + std::size_t(k)] = std::uint8_t(crc >> (24 - 8 * k));
    at += 12 + length;
  }
  return out;
}

void check(std::span<const std::uint8_t> bytes) {
  auto info = io::read_png_info(bytes);
  if (!info) {
    // Without a valid header no reader may succeed.
    if (io::decode_png(bytes).ok() || io::decode_png_gray(bytes).ok()) __builtin_trap();
    return;
  }
  if (info->width < 1 || info->height < 1 || info->width > kMaxImageSide ||
      info->height > kMaxImageSide)
    __builtin_trap();
  // A few kilobytes can describe a gigabyte of pixels; only the small ones are decoded so
  // that a run stays within the fuzzer's memory limit.
  if (std::int64_t(info->width) * info->height > (1 << 22)) return;

  auto rgba = io::decode_png(bytes);
  auto gray = io::decode_png_gray(bytes);
  if (rgba && (rgba->width() != info->width || rgba->height() != info->height)) __builtin_trap();
  if (!gray) return;
  if (info->color_type != io::PngColorType::gray || !rgba) __builtin_trap();
  if (gray->width() != info->width || gray->height() != info->height) __builtin_trap();
  // libspng's RGBA expansion of grey samples up to 8 bits is exact, so both readings agree.
  if (info->bit_depth <= 8 && !(to_rgba(*gray) == *rgba)) __builtin_trap();
  auto again = io::encode_png_gray(*gray, 8, io::PngEncodeOptions::fastest());
  if (!again) __builtin_trap();
  auto back = io::decode_png_gray(*again);
  if (!back || !(*back == *gray)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  check(bytes);
  const std::vector<std::uint8_t> fixed = with_fixed_crcs(bytes);
  check(fixed);
  return 0;
}
