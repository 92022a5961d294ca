#include "rastrum/io/animation.hpp"

#include <gif_lib.h>
#include <webp/demux.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <mutex>
#include <new>
#include <string>

#include "io/animation_decode.hpp"

namespace rastrum::io {
namespace {

constexpr std::int64_t kMaxFrames = detail::AnimationLimits{}.max_frames;
constexpr double kMinFps = 0.01;  // a frame per 100 s: within GIF's 655.35 s frame time
constexpr double kMaxFps = 1000;  // a frame per millisecond, WebP's unit of time
constexpr int kMaxLoopCount = 65535;
// Browsers show GIF frames of 0 or 1 hundredths of a second for 10 hundredths; 2 is the
// shortest delay they honour.
constexpr int kMinGifDelay = 2;
// The lossless WebP effort: WebPConfigLosslessPreset level (0 fastest .. 9 smallest).
constexpr int kWebpLosslessLevel = 1;

// The time from the start of the animation to the start of frame k, in 1/unit seconds,
// rounded to the nearest unit, so that rounding errors never accumulate.
std::int64_t frame_start(std::int64_t k, double fps, double unit) {
  return std::llround(unit * double(k) / fps);
}

std::string size_text(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string gif_error(const char* what, int code) {
  const char* text = GifErrorString(code);
  return std::string("GIF ") + what + ": " + (text ? text : "giflib error " + std::to_string(code));
}

// ---------------------------------------------------------------------------------------
// GIF colour maps

// Up to 256 RGB colours of one frame and the transparent index (-1: none).
struct Palette {
  std::array<GifColorType, 256> colors{};
  int size = 0;
  int transparent = -1;
};

std::uint32_t rgb_of(Rgba8 p) {
  return std::uint32_t(p.r) << 16 | std::uint32_t(p.g) << 8 | p.b;
}

// An open-addressing set of at most 256 colours, each with its palette index.
class ColorSet {
 public:
  void clear() { keys_.fill(0); }
  // The index of `rgb`, added as entry `count` (which then grows) when new; -1 when it is
  // new and `count` has reached `limit`.
  int find_or_add(std::uint32_t rgb, int& count, int limit) {
    const std::uint32_t key = rgb | 0x1000000u;
    std::uint32_t slot = (rgb * 2654435761u) >> 22;  // 10 bits: kSlots
    for (;;) {
      if (keys_[slot] == key) return index_[slot];
      if (keys_[slot] == 0) {
        if (count >= limit) return -1;
        keys_[slot] = key;
        index_[slot] = std::uint8_t(count);
        return count++;
      }
      slot = (slot + 1) & (kSlots - 1);
    }
  }

 private:
  static constexpr std::uint32_t kSlots = 1024;  // at most a quarter full
  std::array<std::uint32_t, kSlots> keys_{};
  std::array<std::uint8_t, kSlots> index_{};
};

// The exact palette of a frame with at most 256 colours, counting all pixels with alpha
// below 128 as one transparent colour, and its indices (file order, top row first). False
// when the frame has more colours.
bool exact_palette(const Image& frame, ColorSet& set, Palette& palette,
                   std::vector<std::uint8_t>& indices) {
  const int w = frame.width(), h = frame.height();
  set.clear();
  int count = 0;
  bool transparent = false;
  for (int y = 0; y < h; ++y) {
    std::span<const Rgba8> row = frame.row(h - 1 - y);
    std::uint8_t* out = indices.data() + std::size_t(y) * std::size_t(w);
    for (int x = 0; x < w; ++x) {
      const Rgba8 p = row[std::size_t(x)];
      if (p.a < 128) {
        transparent = true;
        out[x] = 0;
        continue;
      }
      const int before = count;
      const int index = set.find_or_add(rgb_of(p), count, 256);
      if (index < 0) return false;
      if (count != before) palette.colors[std::size_t(index)] = {p.r, p.g, p.b};
      out[x] = std::uint8_t(index);
    }
  }
  if (count + (transparent ? 1 : 0) > 256) return false;
  palette.size = count;
  if (transparent) {
    palette.transparent = count;
    palette.colors[std::size_t(count)] = {0, 0, 0};
    palette.size = count + 1;
    for (int y = 0; y < h; ++y) {
      std::span<const Rgba8> row = frame.row(h - 1 - y);
      std::uint8_t* out = indices.data() + std::size_t(y) * std::size_t(w);
      for (int x = 0; x < w; ++x)
        if (row[std::size_t(x)].a < 128) out[x] = std::uint8_t(count);
    }
  }
  return true;
}

// The nearest palette entry (squared RGB distance, the lower index on a tie), exact and
// quick: RGB space is cut into 16^3 cells of 16^3 colours, and the first query in a cell
// lists the entries that can be nearest to some colour of the cell (those whose distance
// to the cell is at most the smallest farthest distance of any entry); later queries there
// look at those only.
class NearestColor {
 public:
  NearestColor(const Palette& palette, int count) : palette_(palette), n_(count) {}

  int find(int r, int g, int b) {
    const std::size_t cell = std::size_t((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4));
    if (first_[cell] < 0) build(cell);
    const std::uint8_t* entry = candidates_.data() + first_[cell];
    int best = entry[0], best_d = INT_MAX;
    for (int k = 0; k < count_[cell]; ++k) {
      const GifColorType& c = palette_.colors[entry[k]];
      const int dr = c.Red - r, dg = c.Green - g, db = c.Blue - b;
      const int d = dr * dr + dg * dg + db * db;
      if (d < best_d || (d == best_d && entry[k] < best)) {
        best_d = d;
        best = entry[k];
      }
    }
    return best;
  }

 private:
  void build(std::size_t cell) {
    const int lo[3] = {int(cell >> 8) << 4, int((cell >> 4) & 15) << 4, int(cell & 15) << 4};
    std::array<int, 256> near{};
    int bound = INT_MAX;
    for (int e = 0; e < n_; ++e) {
      const GifColorType& c = palette_.colors[std::size_t(e)];
      const int v[3] = {c.Red, c.Green, c.Blue};
      int nearest = 0, farthest = 0;
      for (int k = 0; k < 3; ++k) {
        const int below = lo[k] - v[k], above = v[k] - (lo[k] + 15);
        const int inside = std::max({below, above, 0});
        nearest += inside * inside;
        const int far = std::max(std::abs(v[k] - lo[k]), std::abs(v[k] - lo[k] - 15));
        farthest += far * far;
      }
      near[std::size_t(e)] = nearest;
      bound = std::min(bound, farthest);
    }
    first_[cell] = int(candidates_.size());
    for (int e = 0; e < n_; ++e)
      if (near[std::size_t(e)] <= bound) candidates_.push_back(std::uint8_t(e));
    count_[cell] = int(candidates_.size()) - first_[cell];
  }

  const Palette& palette_;
  int n_;
  std::vector<int> first_ = std::vector<int>(4096, -1);  // offset in candidates_, -1: not built
  std::vector<int> count_ = std::vector<int>(4096, 0);
  std::vector<std::uint8_t> candidates_;
};

// giflib's colour quantizer sorts with a file-scope variable, so calls must not overlap.
std::mutex& quantizer_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Scratch buffers of the GIF encoder, kept between frames.
struct GifScratch {
  ColorSet set;
  std::vector<std::uint8_t> indices;
  std::vector<GifByteType> red, green, blue, quantized;
  std::vector<int> error_a, error_b;
};

// A palette for a frame with more than 256 colours: giflib's median cut (GifQuantizeBuffer)
// over the frame's opaque pixels, each entry then moved to the mean of the pixels it was
// chosen for (giflib's entries are means of colours cut to 5 bits, biased low by up to 7),
// and the pixels mapped to it with serpentine Floyd-Steinberg error diffusion. Pixels with
// alpha below 128 take the transparent index and neither take nor pass on error.
Status reduced_palette(const Image& frame, GifScratch& s, Palette& palette) {
  const int w = frame.width(), h = frame.height();
  s.red.clear();
  s.green.clear();
  s.blue.clear();
  bool transparent = false;
  for (int y = 0; y < h; ++y) {
    for (Rgba8 p : frame.row(h - 1 - y)) {
      if (p.a < 128) {
        transparent = true;
        continue;
      }
      s.red.push_back(p.r);
      s.green.push_back(p.g);
      s.blue.push_back(p.b);
    }
  }
  const std::size_t n = s.red.size();
  s.quantized.resize(n);
  int size = transparent ? 255 : 256;
  {
    std::lock_guard<std::mutex> lock(quantizer_mutex());
    if (GifQuantizeBuffer(unsigned(n), 1, &size, s.red.data(), s.green.data(), s.blue.data(),
                          s.quantized.data(), palette.colors.data()) != GIF_OK)
      return make_error("GIF colour reduction failed (out of memory)");
  }
  size = std::clamp(size, 1, transparent ? 255 : 256);
  std::array<std::array<std::uint64_t, 4>, 256> sums{};
  for (std::size_t k = 0; k < n; ++k) {
    std::array<std::uint64_t, 4>& sum = sums[s.quantized[k]];
    sum[0] += s.red[k];
    sum[1] += s.green[k];
    sum[2] += s.blue[k];
    sum[3] += 1;
  }
  for (int k = 0; k < size; ++k) {
    const std::array<std::uint64_t, 4>& sum = sums[std::size_t(k)];
    if (sum[3] == 0) continue;
    auto mean = [&](std::uint64_t total) {
      return GifByteType((2 * total + sum[3]) / (2 * sum[3]));
    };
    palette.colors[std::size_t(k)] = {mean(sum[0]), mean(sum[1]), mean(sum[2])};
  }
  palette.size = size;
  if (transparent) {
    palette.transparent = size;
    palette.colors[std::size_t(size)] = {0, 0, 0};
    palette.size = size + 1;
  }

  NearestColor nearest(palette, size);
  // Errors in sixteenths, three channels per pixel, one pixel of margin either side.
  const std::size_t row_len = 3 * (std::size_t(w) + 2);
  s.error_a.assign(row_len, 0);
  s.error_b.assign(row_len, 0);
  std::vector<int>* current = &s.error_a;
  std::vector<int>* next = &s.error_b;
  for (int y = 0; y < h; ++y) {
    std::fill(next->begin(), next->end(), 0);
    std::span<const Rgba8> row = frame.row(h - 1 - y);
    std::uint8_t* out = s.indices.data() + std::size_t(y) * std::size_t(w);
    const bool backwards = (y & 1) != 0;
    const int dir = backwards ? -1 : 1;
    for (int step = 0; step < w; ++step) {
      const int x = backwards ? w - 1 - step : step;
      const Rgba8 p = row[std::size_t(x)];
      if (p.a < 128) {
        out[x] = std::uint8_t(palette.transparent);
        continue;
      }
      const std::size_t at = 3 * std::size_t(x + 1);
      const int channel[3] = {p.r, p.g, p.b};
      int value[3];
      for (int c = 0; c < 3; ++c)
        value[c] = std::clamp(channel[c] + (((*current)[at + std::size_t(c)] + 8) >> 4), 0, 255);
      const int index = nearest.find(value[0], value[1], value[2]);
      out[x] = std::uint8_t(index);
      const GifColorType& chosen = palette.colors[std::size_t(index)];
      const int got[3] = {chosen.Red, chosen.Green, chosen.Blue};
      const std::size_t ahead = std::size_t(std::ptrdiff_t(at) + 3 * dir);
      const std::size_t behind = std::size_t(std::ptrdiff_t(at) - 3 * dir);
      for (int c = 0; c < 3; ++c) {
        const int e = value[c] - got[c];
        const std::size_t cc = std::size_t(c);
        (*current)[ahead + cc] += 7 * e;
        (*next)[behind + cc] += 3 * e;
        (*next)[at + cc] += 5 * e;
        (*next)[ahead + cc] += e;
      }
    }
    std::swap(current, next);
  }
  return {};
}

int gif_write(GifFileType* gif, const GifByteType* data, int length) {
  if (length <= 0) return 0;
  auto* out = static_cast<std::vector<std::uint8_t>*>(gif->UserData);
  try {
    out->insert(out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    return 0;
  }
  return length;
}

struct MapDeleter {
  void operator()(ColorMapObject* map) const { GifFreeMapObject(map); }
};

}  // namespace

// ---------------------------------------------------------------------------------------
// Encoder

struct AnimationEncoder::State {
  AnimationFormat format = AnimationFormat::webp;
  int width = 0, height = 0;
  AnimationOptions options;
  std::int64_t frames = 0;
  bool finished = false;
  std::string failure;  // a library call failed: the stream is broken

  WebPAnimEncoder* webp = nullptr;
  WebPConfig config{};
  std::vector<std::uint8_t> rgba;  // one frame, top row first

  GifFileType* gif = nullptr;
  std::vector<std::uint8_t> gif_bytes;
  GifScratch scratch;

  Status open_webp();
  Status open_gif();
  Status add_webp_frame(const Image& frame);
  Status add_gif_frame(const Image& frame);

  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State() {
    if (webp) WebPAnimEncoderDelete(webp);
    if (gif) {
      int code = 0;
      EGifCloseFile(gif, &code);
    }
  }
};

AnimationEncoder::AnimationEncoder(std::unique_ptr<State> state) : state_(std::move(state)) {}
AnimationEncoder::AnimationEncoder(AnimationEncoder&&) noexcept = default;
AnimationEncoder& AnimationEncoder::operator=(AnimationEncoder&&) noexcept = default;
AnimationEncoder::~AnimationEncoder() = default;

Status AnimationEncoder::State::open_webp() {
  State& s = *this;
  WebPAnimEncoderOptions options;
  if (!WebPAnimEncoderOptionsInit(&options)) return make_error("WebP encoder: version mismatch");
  options.anim_params.loop_count = s.options.loop_count;
  options.anim_params.bgcolor = 0;  // transparent, as decoders start the canvas
  options.minimize_size = 0;
  options.allow_mixed = 0;
  options.verbose = 0;
  if (!WebPConfigInit(&s.config) || !WebPConfigLosslessPreset(&s.config, kWebpLosslessLevel))
    return make_error("WebP encoder: version mismatch");
  s.config.lossless = 1;
  s.config.exact = 1;  // keep the colour of transparent pixels
  s.config.thread_level = 0;
  if (!WebPValidateConfig(&s.config)) return make_error("WebP encoder: invalid configuration");
  s.webp = WebPAnimEncoderNew(s.width, s.height, &options);
  if (!s.webp) return make_error("WebP encoder: out of memory");
  s.rgba.resize(std::size_t(s.width) * std::size_t(s.height) * 4);
  return {};
}

Status AnimationEncoder::State::open_gif() {
  State& s = *this;
  int code = 0;
  s.gif = EGifOpen(&s.gif_bytes, gif_write, &code);
  if (!s.gif) return make_error(gif_error("encoder", code));
  EGifSetGifVersion(s.gif, true);
  if (EGifPutScreenDesc(s.gif, s.width, s.height, 8, 0, nullptr) != GIF_OK)
    return make_error(gif_error("header", s.gif->Error));
  // NETSCAPE2.0 counts the repeats after the first showing; a single showing has no block.
  if (s.options.loop_count != 1) {
    const int repeats = s.options.loop_count == 0 ? 0 : s.options.loop_count - 1;
    const GifByteType loop[3] = {1, GifByteType(repeats & 0xff), GifByteType(repeats >> 8)};
    if (EGifPutExtensionLeader(s.gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(s.gif, 11, "NETSCAPE2.0") != GIF_OK ||
        EGifPutExtensionBlock(s.gif, 3, loop) != GIF_OK || EGifPutExtensionTrailer(s.gif) != GIF_OK)
      return make_error(gif_error("loop extension", s.gif->Error));
  }
  s.scratch.indices.resize(std::size_t(s.width) * std::size_t(s.height));
  return {};
}

Status AnimationEncoder::State::add_webp_frame(const Image& frame) {
  State& s = *this;
  const std::int64_t start = frame_start(s.frames, s.options.fps, 1000);
  const std::int64_t end = frame_start(s.frames + 1, s.options.fps, 1000);
  if (end > INT_MAX) return make_error("WebP animation: longer than 2^31 milliseconds");
  const std::size_t row_bytes = std::size_t(s.width) * 4;
  for (int y = 0; y < s.height; ++y)
    std::memcpy(s.rgba.data() + std::size_t(y) * row_bytes, frame.row(s.height - 1 - y).data(),
                row_bytes);
  WebPPicture picture;
  if (!WebPPictureInit(&picture)) return make_error("WebP encoder: version mismatch");
  picture.width = s.width;
  picture.height = s.height;
  picture.use_argb = 1;
  if (!WebPPictureImportRGBA(&picture, s.rgba.data(), int(row_bytes))) {
    WebPPictureFree(&picture);
    return make_error("WebP encoder: out of memory");
  }
  const int ok = WebPAnimEncoderAdd(s.webp, &picture, int(start), &s.config);
  WebPPictureFree(&picture);
  if (!ok) {
    s.failure = std::string("WebP encoder: ") + WebPAnimEncoderGetError(s.webp);
    return make_error(s.failure);
  }
  return {};
}

Status AnimationEncoder::State::add_gif_frame(const Image& frame) {
  State& s = *this;
  Palette palette;
  if (!exact_palette(frame, s.scratch.set, palette, s.scratch.indices)) {
    palette = Palette{};
    if (Status st = reduced_palette(frame, s.scratch, palette); !st) return st;
  }
  int bits = 1;
  while ((1 << bits) < palette.size)
    ++bits;
  std::unique_ptr<ColorMapObject, MapDeleter> map(
      GifMakeMapObject(1 << bits, palette.colors.data()));
  if (!map) return make_error("GIF encoder: out of memory");

  const std::int64_t k = s.frames;
  const std::int64_t delay =
      frame_start(k + 1, s.options.fps, 100) - frame_start(k, s.options.fps, 100);
  GraphicsControlBlock gcb{};
  // Every frame covers the whole canvas: it is cleared after showing so that the next
  // frame's transparent pixels show nothing of it.
  gcb.DisposalMode = DISPOSE_BACKGROUND;
  gcb.UserInputFlag = false;
  gcb.DelayTime = int(std::clamp<std::int64_t>(delay, kMinGifDelay, 65535));
  gcb.TransparentColor = palette.transparent;
  GifByteType extension[4];
  const std::size_t length = EGifGCBToExtension(&gcb, extension);
  auto fail = [&](const char* what) {
    s.failure = gif_error(what, s.gif->Error);
    return make_error(s.failure);
  };
  if (EGifPutExtension(s.gif, GRAPHICS_EXT_FUNC_CODE, int(length), extension) != GIF_OK)
    return fail("graphics control");
  if (EGifPutImageDesc(s.gif, 0, 0, s.width, s.height, false, map.get()) != GIF_OK)
    return fail("image descriptor");
  for (int y = 0; y < s.height; ++y) {
    if (EGifPutLine(s.gif, s.scratch.indices.data() + std::size_t(y) * std::size_t(s.width),
                    s.width) != GIF_OK)
      return fail("image data");
  }
  return {};
}

Result<AnimationFormat> animation_format_for(std::string_view file_name) {
  const std::size_t dot = file_name.rfind('.');
  std::string extension;
  if (dot != std::string_view::npos) {
    for (char c : file_name.substr(dot))
      extension += char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  }
  if (extension == ".webp") return AnimationFormat::webp;
  if (extension == ".gif") return AnimationFormat::gif;
  std::string message(1, '"');
  message.append(file_name);
  message += "\": not an animation file name; the supported extensions are .webp and .gif";
  return make_error(std::move(message));
}

Result<AnimationEncoder> AnimationEncoder::create(AnimationFormat format, int width, int height,
                                                  const AnimationOptions& options) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    return make_error("animation size must be 1.." + std::to_string(kMaxImageSide) +
                      " per side, got " + size_text(width, height));
  }
  if (!std::isfinite(options.fps) || options.fps < kMinFps || options.fps > kMaxFps) {
    return make_error("animation fps must be a finite number in 0.01..1000, got " +
                      std::to_string(options.fps));
  }
  if (options.loop_count < 0 || options.loop_count > kMaxLoopCount) {
    return make_error("animation loop count must be 0 (forever) .. 65535, got " +
                      std::to_string(options.loop_count));
  }
  if (format != AnimationFormat::webp && format != AnimationFormat::gif)
    return make_error("animation format unknown");
  auto state = std::make_unique<State>();
  state->format = format;
  state->width = width;
  state->height = height;
  state->options = options;
  Status opened = format == AnimationFormat::webp ? state->open_webp() : state->open_gif();
  if (!opened) return opened.error();
  return AnimationEncoder(std::move(state));
}

Status AnimationEncoder::add_frame(const Image& frame) {
  if (!state_) return make_error("animation encoder: used after being moved from");
  State& s = *state_;
  if (s.finished) return make_error("animation encoder: add_frame after finish");
  if (!s.failure.empty()) return make_error("animation encoder failed earlier: " + s.failure);
  if (frame.width() != s.width || frame.height() != s.height) {
    return make_error("animation frame " + std::to_string(s.frames) + " is " +
                      size_text(frame.width(), frame.height()) + ", the animation is " +
                      size_text(s.width, s.height));
  }
  if (s.frames >= kMaxFrames)
    return make_error("animation: more than " + std::to_string(kMaxFrames) + " frames");
  Status added =
      s.format == AnimationFormat::webp ? s.add_webp_frame(frame) : s.add_gif_frame(frame);
  if (!added) return added;
  ++s.frames;
  return {};
}

Result<std::vector<std::uint8_t>> AnimationEncoder::finish() {
  if (!state_) return make_error("animation encoder: used after being moved from");
  State& s = *state_;
  if (s.finished) return make_error("animation encoder: finish called twice");
  s.finished = true;
  if (!s.failure.empty()) return make_error("animation encoder failed earlier: " + s.failure);
  if (s.frames == 0) return make_error("animation encoder: finish without any frame");
  if (s.format == AnimationFormat::webp) {
    const std::int64_t end = frame_start(s.frames, s.options.fps, 1000);
    if (!WebPAnimEncoderAdd(s.webp, nullptr, int(end), nullptr))
      return make_error(std::string("WebP encoder: ") + WebPAnimEncoderGetError(s.webp));
    WebPData data;
    WebPDataInit(&data);
    if (!WebPAnimEncoderAssemble(s.webp, &data))
      return make_error(std::string("WebP encoder: ") + WebPAnimEncoderGetError(s.webp));
    std::vector<std::uint8_t> bytes(data.bytes, data.bytes + data.size);
    WebPDataClear(&data);
    WebPAnimEncoderDelete(s.webp);
    s.webp = nullptr;
    return bytes;
  }
  int code = 0;
  const int closed = EGifCloseFile(s.gif, &code);
  s.gif = nullptr;
  if (closed != GIF_OK) return make_error(gif_error("trailer", code));
  return std::move(s.gif_bytes);
}

// ---------------------------------------------------------------------------------------
// Decoder

namespace {

using detail::AnimationLimits;

Status check_canvas(const char* format, std::int64_t width, std::int64_t height,
                    std::int64_t frames, const AnimationLimits& limits) {
  const std::string prefix = std::string(format) + ": ";
  if (width < 1 || height < 1 || width > limits.max_side || height > limits.max_side) {
    return make_error(prefix + "canvas " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 1.." + std::to_string(limits.max_side) + " per side");
  }
  if (frames < 1) return make_error(prefix + "no frames");
  if (frames > limits.max_frames) {
    return make_error(prefix + std::to_string(frames) + " frames, more than the " +
                      std::to_string(limits.max_frames) + " accepted");
  }
  if (width * height * frames > limits.max_total_pixels) {
    return make_error(prefix + std::to_string(frames) + " frames of " + std::to_string(width) +
                      "x" + std::to_string(height) + " are more than " +
                      std::to_string(limits.max_total_pixels) + " pixels in all");
  }
  return {};
}

// A frame of the composited canvas (top row first) as an Image (bottom row first).
Result<Image> image_of_canvas(const std::uint8_t* rgba, int width, int height) {
  auto image = Image::create(width, height);
  if (!image) return image.error();
  const std::size_t row_bytes = std::size_t(width) * 4;
  for (int j = 0; j < height; ++j) {
    std::memcpy(image->row(j).data(), rgba + std::size_t(height - 1 - j) * row_bytes, row_bytes);
  }
  return image;
}

struct DemuxDeleter {
  void operator()(WebPDemuxer* demux) const { WebPDemuxDelete(demux); }
};
struct AnimDecoderDeleter {
  void operator()(WebPAnimDecoder* decoder) const { WebPAnimDecoderDelete(decoder); }
};

Result<std::vector<Image>> decode_webp(std::span<const std::uint8_t> bytes,
                                       const AnimationLimits& limits) {
  WebPData data{bytes.data(), bytes.size()};
  // The demuxer reads the chunk structure without allocating any pixels, so the canvas
  // is checked before the decoder allocates it.
  {
    std::unique_ptr<WebPDemuxer, DemuxDeleter> demux(WebPDemux(&data));
    if (!demux) return make_error("WebP: not a complete, valid WebP file");
    const std::int64_t width = WebPDemuxGetI(demux.get(), WEBP_FF_CANVAS_WIDTH);
    const std::int64_t height = WebPDemuxGetI(demux.get(), WEBP_FF_CANVAS_HEIGHT);
    const std::int64_t frames = WebPDemuxGetI(demux.get(), WEBP_FF_FRAME_COUNT);
    if (Status s = check_canvas("WebP", width, height, frames, limits); !s) return s.error();
  }
  WebPAnimDecoderOptions options;
  if (!WebPAnimDecoderOptionsInit(&options)) return make_error("WebP decoder: version mismatch");
  options.color_mode = MODE_RGBA;
  options.use_threads = 0;
  std::unique_ptr<WebPAnimDecoder, AnimDecoderDeleter> decoder(WebPAnimDecoderNew(&data, &options));
  if (!decoder) return make_error("WebP: the animation cannot be decoded");
  WebPAnimInfo info;
  if (!WebPAnimDecoderGetInfo(decoder.get(), &info))
    return make_error("WebP: the animation cannot be decoded");
  if (Status s =
          check_canvas("WebP", info.canvas_width, info.canvas_height, info.frame_count, limits);
      !s)
    return s.error();
  std::vector<Image> frames;
  frames.reserve(info.frame_count);
  while (WebPAnimDecoderHasMoreFrames(decoder.get())) {
    std::uint8_t* rgba = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(decoder.get(), &rgba, &timestamp) || !rgba) {
      return make_error("WebP: frame " + std::to_string(frames.size()) + " does not decode");
    }
    auto image = image_of_canvas(rgba, int(info.canvas_width), int(info.canvas_height));
    if (!image) return image.error();
    frames.push_back(std::move(*image));
  }
  if (frames.size() != info.frame_count)
    return make_error("WebP: fewer frames decode than the file announces");
  return frames;
}

// The block structure of a GIF file, walked before giflib reads it: giflib allocates each
// frame's pixels from its descriptor before reading them, so the sizes are checked first.
Status scan_gif(std::span<const std::uint8_t> b, const AnimationLimits& limits) {
  const std::size_t size = b.size();
  if (size < 13) return make_error("GIF: the file ends inside its header");
  if (std::memcmp(b.data(), "GIF87a", 6) != 0 && std::memcmp(b.data(), "GIF89a", 6) != 0)
    return make_error("GIF: no GIF87a or GIF89a signature");
  const int width = b[6] | b[7] << 8;
  const int height = b[8] | b[9] << 8;
  if (Status s = check_canvas("GIF", width, height, 1, limits); !s) return s;
  std::size_t at = 13;
  auto skip_table = [&](std::uint8_t packed) {
    if ((packed & 0x80) == 0) return true;
    const std::size_t table = std::size_t(3) << ((packed & 7) + 1);
    if (table > size - at) return false;
    at += table;
    return true;
  };
  auto skip_sub_blocks = [&]() {
    for (;;) {
      if (at >= size) return false;
      const std::size_t length = b[at++];
      if (length == 0) return true;
      if (length > size - at) return false;
      at += length;
    }
  };
  if (!skip_table(b[10])) return make_error("GIF: the file ends inside its global colour table");
  std::int64_t frames = 0, frame_pixels = 0;
  for (;;) {
    if (at >= size) return make_error("GIF: the file ends before its trailer");
    const std::uint8_t introducer = b[at++];
    if (introducer == 0x3B) break;
    if (introducer == 0x21) {
      if (at >= size || (++at, !skip_sub_blocks()))
        return make_error("GIF: the file ends inside an extension");
      continue;
    }
    if (introducer != 0x2C) {
      const char* hex = "0123456789abcdef";
      return make_error(std::string("GIF: unknown block 0x") + hex[introducer >> 4] +
                        hex[introducer & 15] + " at byte " + std::to_string(at - 1));
    }
    if (size - at < 9) return make_error("GIF: the file ends inside an image descriptor");
    const int fw = b[at + 4] | b[at + 5] << 8;
    const int fh = b[at + 6] | b[at + 7] << 8;
    const std::uint8_t packed = b[at + 8];
    at += 9;
    if (fw < 1 || fh < 1 || fw > limits.max_side || fh > limits.max_side) {
      return make_error("GIF: frame " + std::to_string(frames) + " is " + size_text(fw, fh) +
                        ", outside 1.." + std::to_string(limits.max_side) + " per side");
    }
    if (!skip_table(packed) || at >= size || (++at, !skip_sub_blocks()))
      return make_error("GIF: the file ends inside frame " + std::to_string(frames));
    ++frames;
    frame_pixels += std::int64_t(fw) * fh;
    if (Status s = check_canvas("GIF", width, height, frames, limits); !s) return s;
    if (frame_pixels > limits.max_total_pixels) {
      return make_error("GIF: the frames hold more than " +
                        std::to_string(limits.max_total_pixels) + " pixels in all");
    }
  }
  if (frames == 0) return make_error("GIF: no frames");
  return {};
}

struct GifReader {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
};

int gif_read(GifFileType* gif, GifByteType* out, int length) {
  auto* reader = static_cast<GifReader*>(gif->UserData);
  if (length <= 0) return 0;
  const std::size_t n = std::min(std::size_t(length), reader->bytes.size() - reader->at);
  std::memcpy(out, reader->bytes.data() + reader->at, n);
  reader->at += n;
  return int(n);
}

struct GifDecoderDeleter {
  void operator()(GifFileType* gif) const {
    int code = 0;
    DGifCloseFile(gif, &code);
  }
};

Result<std::vector<Image>> decode_gif(std::span<const std::uint8_t> bytes,
                                      const AnimationLimits& limits) {
  if (Status s = scan_gif(bytes, limits); !s) return s.error();
  GifReader reader{bytes, 0};
  int code = 0;
  std::unique_ptr<GifFileType, GifDecoderDeleter> gif(DGifOpen(&reader, gif_read, &code));
  if (!gif) return make_error(gif_error("header", code));
  if (DGifSlurp(gif.get()) != GIF_OK) return make_error(gif_error("decode", gif->Error));
  const int width = gif->SWidth, height = gif->SHeight;
  if (Status s = check_canvas("GIF", width, height, gif->ImageCount, limits); !s) return s.error();

  const std::size_t w = std::size_t(width), h = std::size_t(height);
  std::vector<Rgba8> canvas(w * h, Rgba8{0, 0, 0, 0});
  std::vector<Rgba8> saved;
  std::vector<Image> frames;
  frames.reserve(std::size_t(gif->ImageCount));
  for (int k = 0; k < gif->ImageCount; ++k) {
    const SavedImage& image = gif->SavedImages[k];
    GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 0, NO_TRANSPARENT_COLOR};
    // Without a graphics control block (or with a malformed one) the defaults hold.
    (void)DGifSavedExtensionToGCB(gif.get(), k, &gcb);
    const ColorMapObject* map =
        image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    if (!map || !map->Colors)
      return make_error("GIF: frame " + std::to_string(k) + " has no colour map");
    if (!image.RasterBits) return make_error("GIF: frame " + std::to_string(k) + " has no pixels");
    if (gcb.DisposalMode == DISPOSE_PREVIOUS) saved = canvas;
    const GifImageDesc& d = image.ImageDesc;
    // The part of the frame's rectangle inside the canvas (empty, x0 >= x1 or y0 >= y1, for a
    // frame wholly outside it).
    const int x0 = std::max(d.Left, 0), y0 = std::max(d.Top, 0);
    const int x1 = int(std::min<std::int64_t>(std::int64_t(d.Left) + d.Width, width));
    const int y1 = int(std::min<std::int64_t>(std::int64_t(d.Top) + d.Height, height));
    for (int y = y0; y < y1; ++y) {
      const GifByteType* src = image.RasterBits + std::size_t(y - d.Top) * std::size_t(d.Width);
      Rgba8* dst = canvas.data() + std::size_t(y) * w;
      for (int x = x0; x < x1; ++x) {
        const int index = src[x - d.Left];
        if (index == gcb.TransparentColor) continue;
        if (index < map->ColorCount) {
          const GifColorType c = map->Colors[index];
          dst[x] = Rgba8{c.Red, c.Green, c.Blue, 255};
        } else {
          dst[x] = Rgba8{0, 0, 0, 255};  // an index past the colour map shows black
        }
      }
    }
    auto frame =
        image_of_canvas(reinterpret_cast<const std::uint8_t*>(canvas.data()), width, height);
    if (!frame) return frame.error();
    frames.push_back(std::move(*frame));
    if (gcb.DisposalMode == DISPOSE_BACKGROUND && x0 < x1) {
      // Browsers clear to transparent rather than to the background colour.
      for (int y = y0; y < y1; ++y)
        std::fill(canvas.begin() + std::ptrdiff_t(std::size_t(y) * w + std::size_t(x0)),
                  canvas.begin() + std::ptrdiff_t(std::size_t(y) * w + std::size_t(x1)),
                  Rgba8{0, 0, 0, 0});
    } else if (gcb.DisposalMode == DISPOSE_PREVIOUS) {
      canvas.swap(saved);
    }
  }
  return frames;
}

}  // namespace

namespace detail {

Result<std::vector<Image>> decode_animation(std::span<const std::uint8_t> bytes,
                                            const AnimationLimits& limits) {
  if (bytes.size() >= 12 && std::memcmp(bytes.data(), "RIFF", 4) == 0 &&
      std::memcmp(bytes.data() + 8, "WEBP", 4) == 0)
    return decode_webp(bytes, limits);
  if (bytes.size() >= 6 && std::memcmp(bytes.data(), "GIF8", 4) == 0)
    return decode_gif(bytes, limits);
  return make_error("animation: neither a WebP (RIFF/WEBP) nor a GIF (GIF87a/GIF89a) file");
}

}  // namespace detail

Result<std::vector<Image>> decode_animation(std::span<const std::uint8_t> bytes) {
  return detail::decode_animation(bytes, detail::AnimationLimits{});
}

}  // namespace rastrum::io
