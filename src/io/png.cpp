#include "rastrum/io/png.hpp"

#include <spng.h>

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

}  // namespace

Result<std::vector<std::uint8_t>> encode_png(const Image& image) {
  SpngPtr ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) return make_error("PNG encoder: out of memory");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(image.width());
  ihdr.height = std::uint32_t(image.height());
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  if (int rc = spng_set_ihdr(ctx.get(), &ihdr)) return spng_failure("header", rc);

  if (int rc = spng_encode_image(ctx.get(), nullptr, 0, SPNG_FMT_PNG,
                                 SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE))
    return spng_failure("encode", rc);
  const std::size_t row_bytes = std::size_t(image.width()) * 4;
  for (int j = image.height() - 1; j >= 0; --j) {  // top row of the file first
    int rc = spng_encode_row(ctx.get(), image.row(j).data(), row_bytes);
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

Result<Image> decode_png(std::span<const std::uint8_t> bytes) {
  SpngPtr ctx(spng_ctx_new(0));
  if (!ctx) return make_error("PNG decoder: out of memory");
  spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  spng_set_image_limits(ctx.get(), kMaxImageSide, kMaxImageSide);
  spng_set_chunk_limits(ctx.get(), 1u << 24, 1u << 26);
  if (int rc = spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()))
    return spng_failure("read", rc);
  spng_ihdr ihdr{};
  if (int rc = spng_get_ihdr(ctx.get(), &ihdr)) return spng_failure("header", rc);
  auto image = Image::create(int(ihdr.width), int(ihdr.height));
  if (!image) return image.error();
  std::size_t size = 0;
  if (int rc = spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size))
    return spng_failure("decode", rc);
  std::vector<std::uint8_t> rgba(size);
  if (int rc = spng_decode_image(ctx.get(), rgba.data(), size, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS))
    return spng_failure("decode", rc);
  const int w = image->width(), h = image->height();
  for (int j = 0; j < h; ++j) {
    std::memcpy(image->row(j).data(), rgba.data() + std::size_t(h - 1 - j) * std::size_t(w) * 4,
                std::size_t(w) * 4);
  }
  return image;
}

Result<std::vector<std::uint8_t>> read_file(const std::string& path) {
  std::FILE* f = path == "-" ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) return make_error(path + ": " + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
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
