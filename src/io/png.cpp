#include "rastrum/io/png.hpp"

#include <spng.h>
#include <zlib.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace rastrum::io {
namespace {

struct SpngDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using SpngPtr = std::unique_ptr<spng_ctx, SpngDeleter>;

Error spng_failure(const char* what, int code) {
  return make_error(std::string("PNG ") + what + ": " + spng_strerror(code));
}

// CRC-32 of the PNG specification (zlib's, the same polynomial).
std::uint32_t crc32_of(std::span<const std::uint8_t> data) {
  return std::uint32_t(::crc32(::crc32(0L, Z_NULL, 0), data.data(), uInt(data.size())));
}

// libspng reads the header fields without waiting for their CRC; a header is only valid
// once the whole IHDR chunk (signature 8, length and type 8, fields 13, CRC 4) is there.
constexpr std::size_t kHeaderBytes = 33;

Status check_header_crc(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kHeaderBytes) return make_error("PNG header: the file ends inside IHDR");
  const std::uint32_t stored = std::uint32_t(bytes[29]) << 24 | std::uint32_t(bytes[30]) << 16 |
                               std::uint32_t(bytes[31]) << 8 | bytes[32];
  if (crc32_of(bytes.subspan(12, 17)) != stored) return make_error("PNG header: IHDR CRC mismatch");
  return {};
}

// A decoder reading `bytes`, with CRC checking and the size limits set, and the header read
// and validated.
struct Decoder {
  SpngPtr ctx;
  spng_ihdr ihdr{};
};

Result<Decoder> open_decoder(std::span<const std::uint8_t> bytes) {
  Decoder d{SpngPtr(spng_ctx_new(0)), {}};
  if (!d.ctx) return make_error("PNG decoder: out of memory");
  spng_set_crc_action(d.ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  // The size limit applies while the header is read, before any image memory exists.
  spng_set_image_limits(d.ctx.get(), kMaxImageSide, kMaxImageSide);
  spng_set_chunk_limits(d.ctx.get(), 1u << 24, 1u << 26);
  if (int rc = spng_set_png_buffer(d.ctx.get(), bytes.data(), bytes.size()))
    return spng_failure("read", rc);
  if (int rc = spng_get_ihdr(d.ctx.get(), &d.ihdr)) return spng_failure("header", rc);
  if (Status s = check_header_crc(bytes); !s) return s.error();
  return d;
}

// Reads the chunks after the image data up to IEND and checks that the file holds a whole
// IEND chunk, so that a file cut short anywhere is an error, not only one cut inside its
// pixels (libspng stops reading where the image data ends).
Status read_to_end(spng_ctx* ctx, std::span<const std::uint8_t> bytes) {
  if (int rc = spng_decode_chunks(ctx)) return spng_failure("decode", rc);
  std::size_t at = 8;
  while (bytes.size() - at >= 12) {
    const std::size_t length = std::size_t(bytes[at]) << 24 | std::size_t(bytes[at + 1]) << 16 |
                               std::size_t(bytes[at + 2]) << 8 | bytes[at + 3];
    if (std::memcmp(bytes.data() + at + 4, "IEND", 4) == 0) return {};
    if (length > bytes.size() - at - 12) break;
    at += 12 + length;
  }
  return make_error("PNG: the file ends before its IEND chunk");
}

PngColorType color_type_of(int spng_color_type) {
  switch (spng_color_type) {
    case SPNG_COLOR_TYPE_GRAYSCALE:
      return PngColorType::gray;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      return PngColorType::gray_alpha;
    case SPNG_COLOR_TYPE_TRUECOLOR:
      return PngColorType::rgb;
    case SPNG_COLOR_TYPE_INDEXED:
      return PngColorType::indexed;
    default:
      return PngColorType::rgba;  // libspng has validated the header: truecolour with alpha
  }
}

Status apply_options(spng_ctx* ctx, const PngEncodeOptions& options, bool packed_or_indexed) {
  int level = options.compression_level;
  if (level == kPngAutomaticLevel) level = packed_or_indexed ? 3 : 6;
  if (level < 0 || level > 9) {
    return make_error("PNG compression level must be in 0..9, got " + std::to_string(level));
  }
  if (int rc = spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, level))
    return spng_failure("options", rc);
  const int strategy = options.strategy == PngStrategy::run_length ? Z_RLE : Z_DEFAULT_STRATEGY;
  if (int rc = spng_set_option(ctx, SPNG_IMG_COMPRESSION_STRATEGY, strategy))
    return spng_failure("options", rc);
  const bool unfiltered = options.filter == PngFilter::none ||
                          (options.filter == PngFilter::automatic && packed_or_indexed);
  const int choice = unfiltered ? SPNG_DISABLE_FILTERING : SPNG_FILTER_CHOICE_ALL;
  if (int rc = spng_set_option(ctx, SPNG_FILTER_CHOICE, choice)) return spng_failure("options", rc);
  return {};
}

// Encodes an image whose file rows `fill_row(file_row, buffer)` writes, top row first, in the
// layout of the header's colour type and bit depth.
template <class FillRow>
Result<std::vector<std::uint8_t>> encode_rows(spng_ihdr ihdr, const spng_plte* plte,
                                              const spng_trns* trns,
                                              const PngEncodeOptions* options, FillRow fill_row) {
  SpngPtr ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) return make_error("PNG encoder: out of memory");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (options) {
    const bool packed_or_indexed = ihdr.bit_depth < 8 || ihdr.color_type == SPNG_COLOR_TYPE_INDEXED;
    if (Status s = apply_options(ctx.get(), *options, packed_or_indexed); !s) return s.error();
  }
  if (int rc = spng_set_ihdr(ctx.get(), &ihdr)) return spng_failure("header", rc);
  if (plte) {
    spng_plte copy = *plte;  // libspng takes a non-const pointer
    if (int rc = spng_set_plte(ctx.get(), &copy)) return spng_failure("palette", rc);
  }
  if (trns) {
    spng_trns copy = *trns;
    if (int rc = spng_set_trns(ctx.get(), &copy)) return spng_failure("transparency", rc);
  }
  if (int rc = spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG,
                                 SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE))
    return spng_failure("encode", rc);
  const int channels = ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ? 4 : 1;
  const std::size_t row_bytes =
      (std::size_t(ihdr.width) * std::size_t(channels) * ihdr.bit_depth + 7) / 8;
  std::vector<std::uint8_t> row(row_bytes);
  for (std::uint32_t y = 0; y < ihdr.height; ++y) {
    const std::uint8_t* data = fill_row(int(y), row.data());
    int rc = spng_encode_row(ctx.get(), data, row_bytes);
    if (rc != 0 && rc != SPNG_EOI) return spng_failure("encode", rc);
  }
  std::size_t size = 0;
  int rc = 0;
  void* buffer = spng_get_png_buffer(ctx.get(), &size, &rc);
  if (!buffer) return spng_failure("encode", rc);
  std::vector<std::uint8_t> bytes(static_cast<std::uint8_t*>(buffer),
                                  static_cast<std::uint8_t*>(buffer) + size);
  std::free(buffer);
  return bytes;
}

// Packs one row of values below 2^depth, most significant bits first as PNG stores them.
void pack_row(std::span<const std::uint8_t> values, int depth, std::uint8_t* out) {
  if (depth == 8) {
    std::memcpy(out, values.data(), values.size());
    return;
  }
  const int per_byte = 8 / depth;
  const std::size_t n = values.size();
  std::size_t whole = n / std::size_t(per_byte);
  // Whole bytes without the per-sample bounds test: the common case, and the hot loop of
  // writing a dithered picture.
  for (std::size_t k = 0; k < whole; ++k) {
    const std::uint8_t* v = values.data() + k * std::size_t(per_byte);
    unsigned byte = 0;
    for (int s = 0; s < per_byte; ++s)
      byte = byte << depth | v[s];
    out[k] = std::uint8_t(byte);
  }
  for (std::size_t start = whole * std::size_t(per_byte), k = whole; start < n;
       start += std::size_t(per_byte), ++k) {
    unsigned byte = 0;
    for (int s = 0; s < per_byte; ++s) {
      const std::size_t i = start + std::size_t(s);
      const unsigned v = i < n ? values[i] : 0u;
      byte |= v << (8 - depth * (s + 1));
    }
    out[k] = std::uint8_t(byte);
  }
}

Result<std::vector<std::uint8_t>> encode_rgba(const Image& image, const PngEncodeOptions* options) {
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(image.width());
  ihdr.height = std::uint32_t(image.height());
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  const int h = image.height();
  return encode_rows(ihdr, nullptr, nullptr, options, [&](int y, std::uint8_t*) {
    // The top row of the file first.
    return reinterpret_cast<const std::uint8_t*>(image.row(h - 1 - y).data());
  });
}

// The encoder of a one-channel image, the values already checked to be below 2^depth.
Result<std::vector<std::uint8_t>> encode_one_channel(const GrayImage& values, int color_type,
                                                     int depth, const spng_plte* plte,
                                                     const spng_trns* trns,
                                                     const PngEncodeOptions& options) {
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(values.width());
  ihdr.height = std::uint32_t(values.height());
  ihdr.bit_depth = std::uint8_t(depth);
  ihdr.color_type = std::uint8_t(color_type);
  const int h = values.height();
  const bool grey = color_type == SPNG_COLOR_TYPE_GRAYSCALE && depth < 8;
  // Grey levels back to samples: v = s * 255 / (2^d - 1) exactly, so s = v / step.
  std::array<std::uint8_t, 256> sample_of{};
  if (grey) {
    const int step = 255 / ((1 << depth) - 1);
    for (int v = 0; v < 256; ++v)
      sample_of[std::size_t(v)] = std::uint8_t(v / step);
  }
  std::vector<std::uint8_t> samples(grey ? std::size_t(values.width()) : 0);
  return encode_rows(ihdr, plte, trns, &options, [&](int y, std::uint8_t* buffer) {
    std::span<const std::uint8_t> row = values.row(h - 1 - y);
    if (depth == 8) return row.data();
    if (grey) {
      for (std::size_t i = 0; i < row.size(); ++i)
        samples[i] = sample_of[row[i]];
      row = samples;
    }
    pack_row(row, depth, buffer);
    return static_cast<const std::uint8_t*>(buffer);
  });
}

}  // namespace

const char* png_color_type_name(PngColorType type) {
  switch (type) {
    case PngColorType::gray:
      return "gray";
    case PngColorType::gray_alpha:
      return "gray-alpha";
    case PngColorType::rgb:
      return "rgb";
    case PngColorType::rgba:
      return "rgba";
    case PngColorType::indexed:
      return "indexed";
  }
  return "unknown";
}

Result<PngInfo> read_png_info(std::span<const std::uint8_t> bytes) {
  auto decoder = open_decoder(bytes);
  if (!decoder) return decoder.error();
  const spng_ihdr& ihdr = decoder->ihdr;
  PngInfo info;
  info.width = int(ihdr.width);
  info.height = int(ihdr.height);
  info.color_type = color_type_of(ihdr.color_type);
  info.bit_depth = ihdr.bit_depth;
  return info;
}

Result<std::vector<std::uint8_t>> encode_png(const Image& image) {
  // No options set: the bytes libspng's defaults give, as this function always wrote.
  return encode_rgba(image, nullptr);
}

Result<std::vector<std::uint8_t>> encode_png(const Image& image, const PngEncodeOptions& options) {
  return encode_rgba(image, &options);
}

Result<std::vector<std::uint8_t>> encode_png_gray(const GrayImage& image, int bit_depth) {
  return encode_png_gray(image, bit_depth, PngEncodeOptions{});
}

Result<std::vector<std::uint8_t>> encode_png_gray(const GrayImage& image, int bit_depth,
                                                  const PngEncodeOptions& options) {
  if (bit_depth != 1 && bit_depth != 2 && bit_depth != 4 && bit_depth != 8) {
    return make_error("grey PNG bit depth must be 1, 2, 4 or 8, got " + std::to_string(bit_depth));
  }
  if (bit_depth < 8) {
    const int step = 255 / ((1 << bit_depth) - 1);
    std::array<bool, 256> is_level{};
    for (int v = 0; v < 256; v += step)
      is_level[std::size_t(v)] = true;
    for (int j = 0; j < image.height(); ++j) {
      std::span<const std::uint8_t> row = image.row(j);
      // Branch-free scan of the row; the slow loop below only runs to name a bad pixel.
      bool all_levels = true;
      for (std::uint8_t v : row)
        all_levels &= is_level[v];
      if (all_levels) continue;
      for (int i = 0; i < image.width(); ++i) {
        if (row[std::size_t(i)] % step != 0) {
          return make_error("grey PNG of bit depth " + std::to_string(bit_depth) + ": pixel (" +
                            std::to_string(i) + ", " + std::to_string(j) + ") is " +
                            std::to_string(row[std::size_t(i)]) + ", not a multiple of " +
                            std::to_string(step));
        }
      }
    }
  }
  return encode_one_channel(image, SPNG_COLOR_TYPE_GRAYSCALE, bit_depth, nullptr, nullptr, options);
}

Result<std::vector<std::uint8_t>> encode_png_indexed(const GrayImage& indices,
                                                     std::span<const Rgba8> palette) {
  return encode_png_indexed(indices, palette, PngEncodeOptions{});
}

Result<std::vector<std::uint8_t>> encode_png_indexed(const GrayImage& indices,
                                                     std::span<const Rgba8> palette,
                                                     const PngEncodeOptions& options) {
  if (palette.empty() || palette.size() > 256) {
    return make_error("PNG palette must have 1..256 colours, got " +
                      std::to_string(palette.size()));
  }
  for (int j = 0; j < indices.height(); ++j) {
    std::span<const std::uint8_t> row = indices.row(j);
    for (int i = 0; i < indices.width(); ++i) {
      if (row[std::size_t(i)] >= palette.size()) {
        return make_error("indexed PNG: pixel (" + std::to_string(i) + ", " + std::to_string(j) +
                          ") has index " + std::to_string(row[std::size_t(i)]) +
                          ", the palette has " + std::to_string(palette.size()) + " colours");
      }
    }
  }
  int depth = 1;
  while ((std::size_t(1) << depth) < palette.size())
    depth *= 2;
  spng_plte plte{};
  plte.n_entries = std::uint32_t(palette.size());
  spng_trns trns{};
  bool translucent = false;
  for (std::size_t k = 0; k < palette.size(); ++k) {
    plte.entries[k] = {palette[k].r, palette[k].g, palette[k].b, 255};
    trns.type3_alpha[k] = palette[k].a;
    if (palette[k].a != 255) {
      translucent = true;
      // tRNS may stop after the last entry that is not opaque.
      trns.n_type3_entries = std::uint32_t(k + 1);
    }
  }
  return encode_one_channel(indices, SPNG_COLOR_TYPE_INDEXED, depth, &plte,
                            translucent ? &trns : nullptr, options);
}

Result<Image> decode_png(std::span<const std::uint8_t> bytes) {
  auto decoder = open_decoder(bytes);
  if (!decoder) return decoder.error();
  spng_ctx* ctx = decoder->ctx.get();
  auto image = Image::create(int(decoder->ihdr.width), int(decoder->ihdr.height));
  if (!image) return image.error();
  std::size_t size = 0;
  if (int rc = spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size))
    return spng_failure("decode", rc);
  std::vector<std::uint8_t> rgba(size);
  if (int rc = spng_decode_image(ctx, rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS))
    return spng_failure("decode", rc);
  if (Status s = read_to_end(ctx, bytes); !s) return s.error();
  const int w = image->width(), h = image->height();
  for (int j = 0; j < h; ++j) {
    std::memcpy(image->row(j).data(), rgba.data() + std::size_t(h - 1 - j) * std::size_t(w) * 4,
                std::size_t(w) * 4);
  }
  return image;
}

Result<GrayImage> decode_png_gray(std::span<const std::uint8_t> bytes) {
  auto decoder = open_decoder(bytes);
  if (!decoder) return decoder.error();
  spng_ctx* ctx = decoder->ctx.get();
  const spng_ihdr& ihdr = decoder->ihdr;
  if (ihdr.color_type != SPNG_COLOR_TYPE_GRAYSCALE) {
    return make_error(std::string("PNG: a grey file (colour type 0) was expected, this one is ") +
                      png_color_type_name(color_type_of(ihdr.color_type)) + " (colour type " +
                      std::to_string(ihdr.color_type) + ")");
  }
  spng_trns trns{};
  if (spng_get_trns(ctx, &trns) == 0) {
    return make_error("PNG: grey file with transparency (tRNS); read it as RGBA instead");
  }
  auto image = GrayImage::create(int(ihdr.width), int(ihdr.height));
  if (!image) return image.error();
  const int w = image->width(), h = image->height(), depth = ihdr.bit_depth;
  const std::size_t row_bytes = (std::size_t(w) * std::size_t(depth) + 7) / 8;
  // One file row of samples (SPNG_FMT_RAW: as stored, 16-bit ones big-endian) to grey levels.
  auto convert_row = [&](const std::uint8_t* src, std::span<std::uint8_t> dst) {
    if (depth == 8) {
      if (src != dst.data()) std::memcpy(dst.data(), src, std::size_t(w));
    } else if (depth == 16) {
      for (int i = 0; i < w; ++i) {
        const unsigned s = unsigned(src[2 * std::size_t(i)]) << 8 | src[2 * std::size_t(i) + 1];
        dst[std::size_t(i)] = std::uint8_t((s * 255u + 32767u) / 65535u);
      }
    } else {
      const int step = 255 / ((1 << depth) - 1);
      const unsigned mask = (1u << depth) - 1u;
      const int per_byte = 8 / depth;
      for (int i = 0; i < w; ++i) {
        const unsigned byte = src[std::size_t(i / per_byte)];
        const int shift = 8 - depth * (i % per_byte + 1);
        dst[std::size_t(i)] = std::uint8_t(((byte >> shift) & mask) * unsigned(step));
      }
    }
  };
  if (ihdr.interlace_method == 0) {
    // Row by row, 8-bit rows straight into the image: no second copy of the picture.
    if (int rc = spng_decode_image(ctx, nullptr, 0, SPNG_FMT_RAW, SPNG_DECODE_PROGRESSIVE))
      return spng_failure("decode", rc);
    std::vector<std::uint8_t> row(depth == 8 ? 0 : row_bytes);
    for (int y = 0; y < h; ++y) {
      std::span<std::uint8_t> dst = image->row(h - 1 - y);
      std::uint8_t* target = depth == 8 ? dst.data() : row.data();
      const int rc = spng_decode_row(ctx, target, row_bytes);
      if (rc != 0 && !(rc == SPNG_EOI && y == h - 1)) return spng_failure("decode", rc);
      convert_row(target, dst);
    }
  } else {
    std::size_t size = 0;
    if (int rc = spng_decoded_image_size(ctx, SPNG_FMT_RAW, &size))
      return spng_failure("decode", rc);
    std::vector<std::uint8_t> raw(size);
    if (int rc = spng_decode_image(ctx, raw.data(), size, SPNG_FMT_RAW, 0))
      return spng_failure("decode", rc);
    for (int y = 0; y < h; ++y)
      convert_row(raw.data() + std::size_t(y) * row_bytes, image->row(h - 1 - y));
  }
  if (Status s = read_to_end(ctx, bytes); !s) return s.error();
  return image;
}

Result<std::vector<std::uint8_t>> read_file(const std::string& path) {
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) return make_error(path + ": " + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
  // A regular file is read in one go into a buffer of its size: growing a vector chunk by
  // chunk copies a large file several times over.
  struct stat info {};
  if (::fstat(::fileno(f), &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0) {
    bytes.resize(std::size_t(info.st_size));
    bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
  }
  std::uint8_t buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
    bytes.insert(bytes.end(), buffer, buffer + n);
  bool failed = std::ferror(f);
  if (f != stdin) std::fclose(f);
  if (failed) return make_error(path + ": read error");
  return bytes;
}

Status write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  if (path == "-") {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout))
      return make_error("standard output: write error");
    return {};
  }
  std::string tmp = path + ".tmp-XXXXXX";
  int fd = mkstemp(tmp.data());
  if (fd < 0) return make_error(path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) {
      int err = errno;
      ::close(fd);
      std::remove(tmp.c_str());
      return make_error(path + ": " + std::strerror(err));
    }
    done += std::size_t(n);
  }
  // mkstemp creates the file 0600; give it the usual permissions of a new file.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::close(fd) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmp.c_str());
    return make_error(path + ": " + std::strerror(err));
  }
  return {};
}

Status write_png(const Image& image, const std::string& path) {
  auto bytes = encode_png(image);
  if (!bytes) return bytes.error();
  return write_file_atomic(path, *bytes);
}

Result<Image> read_png(const std::string& path) {
  auto bytes = read_file(path);
  if (!bytes) return bytes.error();
  auto image = decode_png(*bytes);
  if (!image) return make_error(path + ": " + image.error().message);
  return image;
}

}  // namespace rastrum::io
