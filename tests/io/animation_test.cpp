#include "rastrum/io/animation.hpp"

#include <gif_lib.h>
#include <webp/demux.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "io/animation_decode.hpp"
#include "support/splitmix.hpp"

namespace rastrum::io {
namespace {

using test_support::Rng;
using Bytes = std::vector<std::uint8_t>;

Image random_image(Rng& rng, int w, int h) {
  Image image = Image::create(w, h).value();
  for (Rgba8& p : image.pixels()) {
    const std::uint64_t v = rng.next();
    p = {std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), std::uint8_t(v >> 24)};
  }
  return image;
}

// Pixels drawn from `colors` (transparent ones as alpha 0).
Image palette_image(Rng& rng, int w, int h, const std::vector<Rgba8>& colors) {
  Image image = Image::create(w, h).value();
  for (Rgba8& p : image.pixels())
    p = colors[rng.below(colors.size())];
  return image;
}

std::vector<Rgba8> random_colors(Rng& rng, std::size_t n, bool with_transparent) {
  std::vector<Rgba8> colors;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t v = rng.next();
    colors.push_back({std::uint8_t(v), std::uint8_t(v >> 8), std::uint8_t(v >> 16), 255});
  }
  if (with_transparent) colors.push_back({0, 0, 0, 0});
  return colors;
}

Bytes encode(AnimationFormat format, const std::vector<Image>& frames,
             const AnimationOptions& options = {}) {
  auto encoder = AnimationEncoder::create(format, frames[0].width(), frames[0].height(), options);
  EXPECT_TRUE(encoder.ok()) << encoder.error().message;
  for (const Image& frame : frames) {
    Status s = encoder->add_frame(frame);
    EXPECT_TRUE(s.ok()) << s.message();
  }
  auto bytes = encoder->finish();
  EXPECT_TRUE(bytes.ok()) << bytes.error().message;
  return bytes.ok() ? *bytes : Bytes{};
}

std::vector<Image> decode(const Bytes& bytes) {
  auto frames = decode_animation(bytes);
  EXPECT_TRUE(frames.ok()) << frames.error().message;
  return frames.ok() ? *frames : std::vector<Image>{};
}

// End times (ms) of the frames and the loop count, read by libwebp's own decoder.
struct WebpTiming {
  std::vector<int> end_ms;
  int loop_count = -1;
};

WebpTiming webp_timing(const Bytes& bytes) {
  WebpTiming t;
  WebPData data{bytes.data(), bytes.size()};
  WebPAnimDecoderOptions options;
  WebPAnimDecoderOptionsInit(&options);
  WebPAnimDecoder* dec = WebPAnimDecoderNew(&data, &options);
  if (!dec) return t;
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(dec, &info);
  t.loop_count = int(info.loop_count);
  while (WebPAnimDecoderHasMoreFrames(dec)) {
    std::uint8_t* buf = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(dec, &buf, &timestamp)) break;
    t.end_ms.push_back(timestamp);
  }
  WebPAnimDecoderDelete(dec);
  return t;
}

// Delays (1/100 s), disposal modes and the NETSCAPE2.0 repeat count (-1: no such block)
// read by giflib.
struct GifTiming {
  std::vector<int> delays;
  std::vector<int> disposal;
  int repeats = -1;
  int frames = 0;
};

GifTiming gif_timing(const Bytes& bytes) {
  struct Reader {
    const Bytes* bytes;
    std::size_t at;
  } reader{&bytes, 0};
  auto read = [](GifFileType* gif, GifByteType* out, int n) {
    auto* r = static_cast<Reader*>(gif->UserData);
    const std::size_t k = std::min(std::size_t(n), r->bytes->size() - r->at);
    std::memcpy(out, r->bytes->data() + r->at, k);
    r->at += k;
    return int(k);
  };
  GifTiming t;
  int error = 0;
  GifFileType* gif = DGifOpen(&reader, read, &error);
  if (!gif) return t;
  if (DGifSlurp(gif) == GIF_OK) {
    t.frames = gif->ImageCount;
    for (int k = 0; k < gif->ImageCount; ++k) {
      GraphicsControlBlock gcb;
      if (DGifSavedExtensionToGCB(gif, k, &gcb) == GIF_OK) {
        t.delays.push_back(gcb.DelayTime);
        t.disposal.push_back(gcb.DisposalMode);
      }
      const SavedImage& image = gif->SavedImages[k];
      for (int e = 0; e + 1 < image.ExtensionBlockCount; ++e) {
        const ExtensionBlock& a = image.ExtensionBlocks[e];
        const ExtensionBlock& b = image.ExtensionBlocks[e + 1];
        if (a.Function == APPLICATION_EXT_FUNC_CODE && a.ByteCount == 11 &&
            std::memcmp(a.Bytes, "NETSCAPE2.0", 11) == 0 && b.ByteCount == 3 && b.Bytes[0] == 1)
          t.repeats = b.Bytes[1] | b.Bytes[2] << 8;
      }
    }
  }
  DGifCloseFile(gif, &error);
  return t;
}

TEST(AnimationFormatFor, ExtensionsInAnyCase) {
  EXPECT_EQ(animation_format_for("a.webp").value(), AnimationFormat::webp);
  EXPECT_EQ(animation_format_for("dir.x/B.WebP").value(), AnimationFormat::webp);
  EXPECT_EQ(animation_format_for("x.GIF").value(), AnimationFormat::gif);
  for (const char* name : {"x.png", "gif", "x.gif.txt", ""}) {
    auto r = animation_format_for(name);
    ASSERT_FALSE(r.ok()) << name;
    EXPECT_NE(r.error().message.find(".webp"), std::string::npos);
    EXPECT_NE(r.error().message.find(".gif"), std::string::npos);
  }
}

TEST(AnimationWebp, RoundTripIsExactForRandomFrames) {
  Rng rng{1};
  std::vector<Image> frames;
  for (int k = 0; k < 5; ++k)
    frames.push_back(random_image(rng, 37, 23));
  // A frame that shares most of its pixels with the one before, so that the encoder may
  // store only a part of it.
  Image similar = frames.back();
  similar.at(3, 4) = {1, 2, 3, 4};
  similar.at(30, 20) = {0, 0, 0, 0};
  frames.push_back(similar);
  const Bytes bytes = encode(AnimationFormat::webp, frames);
  ASSERT_GE(bytes.size(), 12u);
  EXPECT_EQ(std::memcmp(bytes.data(), "RIFF", 4), 0);
  const std::vector<Image> back = decode(bytes);
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_TRUE(back[k] == frames[k]) << "frame " << k;
}

TEST(AnimationWebp, OpaqueAndSingleFrames) {
  Rng rng{2};
  Image opaque = random_image(rng, 16, 9);
  for (Rgba8& p : opaque.pixels())
    p.a = 255;
  const std::vector<Image> one = decode(encode(AnimationFormat::webp, {opaque}));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(one[0] == opaque);
  // The row order: (0, 0) is the bottom-left pixel in the image and in the decoded frames.
  Image marked = Image::create(3, 2, {0, 0, 0, 255}).value();
  marked.at(0, 0) = {255, 0, 0, 255};
  const std::vector<Image> back = decode(encode(AnimationFormat::webp, {marked, marked}));
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back[0].at(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(back[0].at(0, 1), (Rgba8{0, 0, 0, 255}));
}

TEST(AnimationWebp, FrameTimesAndLoopCount) {
  Rng rng{3};
  for (double fps : {24.0, 30.0, 7.0, 1000.0 / 3.0}) {
    std::vector<Image> frames;
    for (int k = 0; k < 10; ++k)
      frames.push_back(random_image(rng, 8, 8));
    const WebpTiming t = webp_timing(encode(AnimationFormat::webp, frames, {fps, 3}));
    ASSERT_EQ(t.end_ms.size(), frames.size()) << fps;
    for (std::size_t k = 0; k < frames.size(); ++k)
      EXPECT_EQ(t.end_ms[k], std::llround(1000.0 * double(k + 1) / fps)) << fps << " " << k;
    EXPECT_EQ(t.loop_count, 3);
  }
  std::vector<Image> two{random_image(rng, 4, 4), random_image(rng, 4, 4)};
  EXPECT_EQ(webp_timing(encode(AnimationFormat::webp, two)).loop_count, 0);
}

TEST(AnimationWebp, IdenticalConsecutiveFramesShareOneFrame) {
  // libwebp stores a repeated frame once, showing for the time of both; GIF keeps each.
  const Image a = Image::create(8, 6, {1, 2, 3, 255}).value();
  const Image b = Image::create(8, 6, {9, 2, 3, 255}).value();
  const Bytes webp = encode(AnimationFormat::webp, {a, a, b}, {10, 0});
  const std::vector<Image> back = decode(webp);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[0] == a);
  EXPECT_TRUE(back[1] == b);
  EXPECT_EQ(webp_timing(webp).end_ms, (std::vector<int>{200, 300}));
  EXPECT_EQ(decode(encode(AnimationFormat::gif, {a, a, b})).size(), 3u);
}

TEST(AnimationGif, RoundTripIsExactForFewColoursWithTransparency) {
  Rng rng{4};
  const std::vector<Rgba8> colors = random_colors(rng, 255, true);
  std::vector<Image> frames;
  for (int k = 0; k < 4; ++k)
    frames.push_back(palette_image(rng, 41, 29, colors));
  const Bytes bytes = encode(AnimationFormat::gif, frames);
  ASSERT_GE(bytes.size(), 6u);
  EXPECT_EQ(std::memcmp(bytes.data(), "GIF89a", 6), 0);
  const std::vector<Image> back = decode(bytes);
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_TRUE(back[k] == frames[k]) << "frame " << k;
}

TEST(AnimationGif, RoundTripIsExactForExactly256OpaqueColours) {
  Rng rng{5};
  const std::vector<Rgba8> colors = random_colors(rng, 256, false);
  Image frame = Image::create(16, 16).value();
  for (int k = 0; k < 256; ++k)
    frame.pixels()[std::size_t(k)] = colors[std::size_t(k)];
  const std::vector<Image> back = decode(encode(AnimationFormat::gif, {frame}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0] == frame);
}

TEST(AnimationGif, AlphaBelow128IsTransparentTheRestOpaque) {
  Image frame = Image::create(4, 1).value();
  frame.at(0, 0) = {10, 20, 30, 127};
  frame.at(1, 0) = {10, 20, 30, 128};
  frame.at(2, 0) = {40, 50, 60, 0};
  frame.at(3, 0) = {40, 50, 60, 255};
  const std::vector<Image> back = decode(encode(AnimationFormat::gif, {frame}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].at(0, 0), (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(back[0].at(1, 0), (Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(back[0].at(2, 0), (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(back[0].at(3, 0), (Rgba8{40, 50, 60, 255}));
}

// The mean absolute difference per channel, over the opaque pixels, and over 4x4 blocks'
// mean colours (what the eye sees of error diffusion).
struct MeanError {
  double pixel = 0, block = 0;
};

MeanError mean_error(const Image& a, const Image& b) {
  MeanError e;
  double sum = 0;
  for (std::size_t k = 0; k < a.pixels().size(); ++k) {
    const Rgba8 p = a.pixels()[k], q = b.pixels()[k];
    sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
  }
  e.pixel = sum / (3.0 * double(a.pixels().size()));
  double block_sum = 0;
  int blocks = 0;
  for (int j = 0; j + 4 <= a.height(); j += 4) {
    for (int i = 0; i + 4 <= a.width(); i += 4) {
      double d[3] = {0, 0, 0};
      for (int y = j; y < j + 4; ++y) {
        for (int x = i; x < i + 4; ++x) {
          d[0] += a.at(x, y).r - b.at(x, y).r;
          d[1] += a.at(x, y).g - b.at(x, y).g;
          d[2] += a.at(x, y).b - b.at(x, y).b;
        }
      }
      block_sum += (std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2])) / 16.0;
      ++blocks;
    }
  }
  e.block = block_sum / (3.0 * blocks);
  return e;
}

TEST(AnimationGif, ManyColoursAreReducedClosely) {
  Image gradient = Image::create(160, 120).value();
  for (int j = 0; j < 120; ++j) {
    for (int i = 0; i < 160; ++i) {
      gradient.at(i, j) = {std::uint8_t(i * 255 / 159), std::uint8_t(j * 255 / 119),
                           std::uint8_t((i + j) * 255 / 278), 255};
    }
  }
  Rng rng{6};
  Image noise = random_image(rng, 160, 120);
  for (Rgba8& p : noise.pixels())
    p.a = 255;
  const std::vector<Image> back = decode(encode(AnimationFormat::gif, {gradient, noise}));
  ASSERT_EQ(back.size(), 2u);
  for (const Image& frame : back)
    for (Rgba8 p : frame.pixels())
      ASSERT_EQ(p.a, 255);
  const MeanError g = mean_error(gradient, back[0]);
  const MeanError n = mean_error(noise, back[1]);
  // A gradient over 19200 colours of a surface through RGB: 256 entries are about 16
  // levels apart along each of its two directions (measured 7.4 per pixel, 1.8 over a
  // block).
  EXPECT_LT(g.pixel, 9.0);
  EXPECT_LT(g.block, 2.5);
  // Uniform noise over all 2^24 colours: the entries are about 40 levels apart, and error
  // diffusion keeps the local mean (measured 11.7 per pixel, 1.5 over a block).
  EXPECT_LT(n.pixel, 16.0);
  EXPECT_LT(n.block, 3.0);
}

TEST(AnimationGif, ManyColoursWithTransparency) {
  Rng rng{7};
  Image frame = random_image(rng, 64, 48);
  for (Rgba8& p : frame.pixels())
    p.a = p.a < 64 ? 0 : 255;
  const std::vector<Image> back = decode(encode(AnimationFormat::gif, {frame}));
  ASSERT_EQ(back.size(), 1u);
  for (std::size_t k = 0; k < frame.pixels().size(); ++k) {
    const Rgba8 p = frame.pixels()[k], q = back[0].pixels()[k];
    if (p.a == 0) {
      EXPECT_EQ(q, (Rgba8{0, 0, 0, 0})) << k;
    } else {
      EXPECT_EQ(q.a, 255) << k;
    }
  }
}

TEST(AnimationGif, DelaysAddUpToTheFrameTimes) {
  Rng rng{8};
  const std::vector<Rgba8> colors = random_colors(rng, 8, false);
  for (double fps : {24.0, 30.0, 7.0, 12.5}) {
    std::vector<Image> frames;
    for (int k = 0; k < 30; ++k)
      frames.push_back(palette_image(rng, 6, 5, colors));
    const GifTiming t = gif_timing(encode(AnimationFormat::gif, frames, {fps, 0}));
    ASSERT_EQ(t.delays.size(), frames.size()) << fps;
    long total = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      total += t.delays[k];
      EXPECT_EQ(total, std::llround(100.0 * double(k + 1) / fps)) << fps << " " << k;
      EXPECT_EQ(t.disposal[k], DISPOSE_BACKGROUND);
    }
  }
  // Above 50 fps each frame shows for the shortest delay browsers honour, 2/100 s.
  std::vector<Image> fast(5, palette_image(rng, 4, 4, colors));
  const GifTiming t = gif_timing(encode(AnimationFormat::gif, fast, {100, 0}));
  EXPECT_EQ(t.delays, std::vector<int>(5, 2));
}

TEST(AnimationGif, LoopCountIsTheNumberOfShowings) {
  Rng rng{9};
  const std::vector<Rgba8> colors = random_colors(rng, 3, false);
  const std::vector<Image> frames{palette_image(rng, 5, 5, colors),
                                  palette_image(rng, 5, 5, colors)};
  EXPECT_EQ(gif_timing(encode(AnimationFormat::gif, frames, {10, 0})).repeats, 0);
  EXPECT_EQ(gif_timing(encode(AnimationFormat::gif, frames, {10, 1})).repeats, -1);
  EXPECT_EQ(gif_timing(encode(AnimationFormat::gif, frames, {10, 5})).repeats, 4);
  EXPECT_EQ(gif_timing(encode(AnimationFormat::gif, frames, {10, 5})).frames, 2);
}

TEST(AnimationEncoder, SameBytesEveryTime) {
  Rng rng{10};
  std::vector<Image> frames;
  for (int k = 0; k < 3; ++k)
    frames.push_back(random_image(rng, 30, 20));
  for (AnimationFormat format : {AnimationFormat::webp, AnimationFormat::gif}) {
    const Bytes a = encode(format, frames, {15, 2});
    const Bytes b = encode(format, frames, {15, 2});
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b);
  }
}

TEST(AnimationEncoder, Errors) {
  for (AnimationFormat format : {AnimationFormat::webp, AnimationFormat::gif}) {
    EXPECT_FALSE(AnimationEncoder::create(format, 0, 5).ok());
    EXPECT_FALSE(AnimationEncoder::create(format, 5, kMaxImageSide + 1).ok());
    for (double fps : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e9}) {
      auto r = AnimationEncoder::create(format, 4, 4, {fps, 0});
      ASSERT_FALSE(r.ok()) << fps;
      EXPECT_NE(r.error().message.find("fps"), std::string::npos);
    }
    EXPECT_FALSE(AnimationEncoder::create(format, 4, 4, {24, -1}).ok());
    EXPECT_FALSE(AnimationEncoder::create(format, 4, 4, {24, 65536}).ok());

    auto empty = AnimationEncoder::create(format, 4, 4);
    ASSERT_TRUE(empty.ok());
    auto none = empty->finish();
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().message.find("frame"), std::string::npos);

    auto encoder = AnimationEncoder::create(format, 4, 4);
    ASSERT_TRUE(encoder.ok());
    Status wrong = encoder->add_frame(Image::create(4, 5).value());
    ASSERT_FALSE(wrong.ok());
    EXPECT_NE(wrong.message().find("4x5"), std::string::npos) << wrong.message();
    // A rejected frame leaves the encoder usable.
    ASSERT_TRUE(encoder->add_frame(Image::create(4, 4).value()).ok());
    ASSERT_TRUE(encoder->finish().ok());
    Status late = encoder->add_frame(Image::create(4, 4).value());
    ASSERT_FALSE(late.ok());
    EXPECT_NE(late.message().find("after finish"), std::string::npos);
    EXPECT_FALSE(encoder->finish().ok());

    AnimationEncoder moved = std::move(*encoder);
    EXPECT_FALSE(encoder->add_frame(Image::create(4, 4).value()).ok());
  }
}

// A small file of each format, for the corruption tests.
Bytes small_file(AnimationFormat format) {
  Rng rng{11};
  std::vector<Image> frames;
  for (int k = 0; k < 3; ++k)
    frames.push_back(random_image(rng, 7, 5));
  return encode(format, frames, {10, 0});
}

TEST(AnimationDecode, EveryTruncationIsAnError) {
  for (AnimationFormat format : {AnimationFormat::webp, AnimationFormat::gif}) {
    const Bytes bytes = small_file(format);
    ASSERT_EQ(decode(bytes).size(), 3u);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const std::span<const std::uint8_t> cut(bytes.data(), n);
      EXPECT_FALSE(decode_animation(cut).ok()) << n << " of " << bytes.size();
    }
  }
}

TEST(AnimationDecode, FlippedBytesGiveFramesOrErrors) {
  for (AnimationFormat format : {AnimationFormat::webp, AnimationFormat::gif}) {
    const Bytes bytes = small_file(format);
    Rng rng{12};
    int decoded = 0;
    for (int trial = 0; trial < 1500; ++trial) {
      Bytes bad = bytes;
      const int flips = 1 + int(rng.below(4));
      for (int f = 0; f < flips; ++f)
        bad[rng.below(bad.size())] ^= std::uint8_t(1u << rng.below(8));
      auto frames = decode_animation(bad);
      if (!frames.ok()) {
        EXPECT_FALSE(frames.error().message.empty());
        continue;
      }
      ++decoded;
      ASSERT_FALSE(frames->empty());
      for (const Image& frame : *frames) {
        EXPECT_EQ(frame.width(), (*frames)[0].width());
        EXPECT_EQ(frame.height(), (*frames)[0].height());
      }
    }
    // Some flips land in pixel data and still decode (GIF has no checksum).
    if (format == AnimationFormat::gif) {
      EXPECT_GT(decoded, 0);
    }
  }
}

TEST(AnimationDecode, NotAnAnimation) {
  EXPECT_FALSE(decode_animation({}).ok());
  const Bytes junk{'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E', 'B', 'P'};
  EXPECT_FALSE(decode_animation(junk).ok());
  const Bytes png{0x89, 'P', 'N', 'G', 13, 10, 26, 10, 0, 0, 0, 0};
  auto r = decode_animation(png);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("GIF"), std::string::npos);
}

// A GIF of `frames` records written by hand: screen w x h, no global colour map.
struct HandFrame {
  int left, top, width, height;
  int disposal;
  int transparent;
  std::vector<GifColorType> colors;  // a power of two
  std::vector<GifByteType> indices;  // width * height, top row first
};

Bytes hand_gif(int w, int h, const std::vector<HandFrame>& frames) {
  Bytes out;
  auto write = [](GifFileType* gif, const GifByteType* data, int n) {
    auto* o = static_cast<Bytes*>(gif->UserData);
    o->insert(o->end(), data, data + n);
    return n;
  };
  int error = 0;
  GifFileType* gif = EGifOpen(&out, write, &error);
  EGifSetGifVersion(gif, true);
  EGifPutScreenDesc(gif, w, h, 8, 0, nullptr);
  for (const HandFrame& f : frames) {
    GraphicsControlBlock gcb{f.disposal, false, 10, f.transparent};
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext);
    ColorMapObject* map = GifMakeMapObject(int(f.colors.size()), f.colors.data());
    EGifPutImageDesc(gif, f.left, f.top, f.width, f.height, false, map);
    GifFreeMapObject(map);
    std::vector<GifByteType> indices = f.indices;
    for (int y = 0; y < f.height; ++y)
      EGifPutLine(gif, indices.data() + std::size_t(y * f.width), f.width);
  }
  EGifCloseFile(gif, &error);
  return out;
}

TEST(AnimationDecode, GifFramesAreCompositedWithTheirDisposal) {
  const std::vector<GifColorType> colors{{255, 0, 0}, {0, 0, 255}, {0, 255, 0}, {9, 9, 9}};
  // 1: all red, left in place. 2: a blue 2x2 at (1, 1) of the file, restored to the
  // previous canvas afterwards. 3: a green pixel at (0, 0) and a transparent one beside it,
  // cleared afterwards. 4: a 3x3 frame at (2, 2) reaching past the canvas, its one pixel
  // inside the canvas transparent.
  const std::vector<HandFrame> frames{
      {0, 0, 3, 3, DISPOSE_DO_NOT, -1, colors, std::vector<GifByteType>(9, 0)},
      {1, 1, 2, 2, DISPOSE_PREVIOUS, -1, colors, {1, 1, 1, 1}},
      {0, 0, 2, 1, DISPOSE_BACKGROUND, 3, colors, {2, 3}},
      {2, 2, 3, 3, DISPOSE_DO_NOT, 0, {{1, 2, 3}, {4, 5, 6}}, {0, 1, 0, 1, 0, 0, 0, 0, 0}},
  };
  const std::vector<Image> back = decode(hand_gif(3, 3, frames));
  ASSERT_EQ(back.size(), 4u);
  const Rgba8 red{255, 0, 0, 255}, blue{0, 0, 255, 255}, green{0, 255, 0, 255};
  const Rgba8 clear{0, 0, 0, 0};
  // The file's row y is the image's row 2 - y.
  auto at = [&](int k, int x, int y) { return back[std::size_t(k)].at(x, 2 - y); };
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      EXPECT_EQ(at(0, x, y), red);
  EXPECT_EQ(at(1, 1, 1), blue);
  EXPECT_EQ(at(1, 2, 2), blue);
  EXPECT_EQ(at(1, 0, 0), red);
  EXPECT_EQ(at(2, 0, 0), green);
  EXPECT_EQ(at(2, 1, 0), red);    // transparent: the red below shows
  EXPECT_EQ(at(2, 1, 1), red);    // the blue square was disposed to the previous canvas
  EXPECT_EQ(at(3, 0, 0), clear);  // frame 3's rectangle was cleared
  EXPECT_EQ(at(3, 1, 0), clear);
  EXPECT_EQ(at(3, 2, 0), red);
  EXPECT_EQ(at(3, 2, 2), red);  // index 0 of frame 4 is transparent
}

TEST(AnimationDecode, LimitsAreCheckedBeforeDecoding) {
  // A logical screen wider than kMaxImageSide.
  Bytes wide = small_file(AnimationFormat::gif);
  wide[6] = std::uint8_t((kMaxImageSide + 1) & 0xff);
  wide[7] = std::uint8_t((kMaxImageSide + 1) >> 8);
  auto r = decode_animation(wide);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("canvas"), std::string::npos) << r.error().message;
  for (AnimationFormat format : {AnimationFormat::webp, AnimationFormat::gif}) {
    const Bytes bytes = small_file(format);
    detail::AnimationLimits frames_limit;
    frames_limit.max_frames = 2;
    EXPECT_FALSE(detail::decode_animation(bytes, frames_limit).ok());
    detail::AnimationLimits pixel_limit;
    pixel_limit.max_total_pixels = 7 * 5 * 3 - 1;
    EXPECT_FALSE(detail::decode_animation(bytes, pixel_limit).ok());
    detail::AnimationLimits side_limit;
    side_limit.max_side = 6;
    EXPECT_FALSE(detail::decode_animation(bytes, side_limit).ok());
    detail::AnimationLimits enough;
    enough.max_frames = 3;
    enough.max_total_pixels = 7 * 5 * 3;
    enough.max_side = 7;
    EXPECT_TRUE(detail::decode_animation(bytes, enough).ok());
  }
}

}  // namespace
}  // namespace rastrum::io
