// W7 (error diffusion, 4096 x 4096 grey to one bit with Floyd-Steinberg) in memory: rastrum's
// grey path, its RGBA path on the same picture expanded to r = g = b, and the plain
// reference loop of the workload definition (`naive-cpp-ref`).
//
// rastrum diffuses in place, so each of its runs first copies the input into the working
// image; the copy is part of the timed run. The reference reads the input and writes a
// separate output. Coverage is the number of white pixels: the reference rounds its error
// to whole code values at every pixel, rastrum keeps 2^-16 of a code value, so the two
// patterns differ in detail and their counts slightly.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "workloads.hpp"

namespace rastrum_bench {
namespace {

constexpr int kSide = kW7Side;
constexpr std::uint64_t kPixels = std::uint64_t(kSide) * kSide;

const std::vector<std::uint8_t>& w7() {
  static const std::vector<std::uint8_t> v = w7_gray();
  return v;
}

// The W7 picture as a GrayImage: buffer row y is the y-th row from the top, which rastrum
// stores as row j = side - 1 - y (origin bottom-left) and diffuses first.
rastrum::GrayImage w7_image() {
  rastrum::GrayImage g = rastrum::GrayImage::create(kSide, kSide).value();
  for (int y = 0; y < kSide; ++y) {
    std::copy_n(w7().data() + std::size_t(y) * kSide, kSide, g.row(kSide - 1 - y).data());
  }
  return g;
}

std::string only_black_and_white(std::uint64_t other) {
  if (other == 0) return {};
  return std::to_string(other) + " pixels are neither black nor white";
}

class RastrumGray : public Drawing {
 public:
  RastrumGray() : input_(w7_image()), work_(input_) {}
  void run() override {
    std::copy(input_.pixels().begin(), input_.pixels().end(), work_.pixels().begin());
    status_ = rastrum::halftone::error_diffuse(
        work_, rastrum::halftone::diffusion_kernel(rastrum::halftone::KernelId::floyd_steinberg));
  }
  std::uint64_t coverage() const override {
    return std::uint64_t(std::count(work_.pixels().begin(), work_.pixels().end(), 255));
  }
  std::string check() const override {
    if (!status_) return status_.message();
    return only_black_and_white(
        kPixels - coverage() -
        std::uint64_t(std::count(work_.pixels().begin(), work_.pixels().end(), 0)));
  }

 private:
  rastrum::GrayImage input_, work_;
  rastrum::Status status_;
};

class RastrumRgba : public Drawing {
 public:
  RastrumRgba() : input_(rastrum::to_rgba(w7_image())), work_(input_) {}
  void run() override {
    std::copy(input_.pixels().begin(), input_.pixels().end(), work_.pixels().begin());
    status_ = rastrum::halftone::error_diffuse(
        work_, rastrum::halftone::diffusion_kernel(rastrum::halftone::KernelId::floyd_steinberg));
  }
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    for (rastrum::Rgba8 p : work_.pixels())
      n += p.r == 255;
    return n;
  }
  std::string check() const override {
    if (!status_) return status_.message();
    std::uint64_t other = 0;
    for (rastrum::Rgba8 p : work_.pixels())
      other += (p.r != 0 && p.r != 255) || p.g != p.r || p.b != p.r;
    return only_black_and_white(other);
  }

 private:
  rastrum::Image input_, work_;
  rastrum::Status status_;
};

// The definition's reference: classic Floyd-Steinberg, every row left to right, threshold
// 128, the error buffers in sixteenths of a code value, one byte per output pixel.
class NaiveReference : public Drawing {
 public:
  NaiveReference() : out_(kPixels), current_(kSide + 2), next_(kSide + 2) {}
  void run() override {
    const std::uint8_t* in = w7().data();
    std::fill(current_.begin(), current_.end(), 0);
    for (int y = 0; y < kSide; ++y) {
      std::fill(next_.begin(), next_.end(), 0);
      const std::uint8_t* src = in + std::size_t(y) * kSide;
      std::uint8_t* dst = out_.data() + std::size_t(y) * kSide;
      int* cur = current_.data() + 1;  // one cell of padding on each side
      int* nxt = next_.data() + 1;
      for (int x = 0; x < kSide; ++x) {
        const int value = src[x] + ((cur[x] + 8) >> 4);
        const int output = value >= 128 ? 255 : 0;
        const int error = value - output;
        dst[x] = static_cast<std::uint8_t>(output);
        cur[x + 1] += 7 * error;
        nxt[x - 1] += 3 * error;
        nxt[x] += 5 * error;
        nxt[x + 1] += error;
      }
      std::swap(current_, next_);
    }
  }
  std::uint64_t coverage() const override {
    return std::uint64_t(std::count(out_.begin(), out_.end(), 255));
  }
  std::string check() const override {
    return only_black_and_white(kPixels - coverage() -
                                std::uint64_t(std::count(out_.begin(), out_.end(), 0)));
  }

 private:
  std::vector<std::uint8_t> out_;
  std::vector<int> current_, next_;
};

Workload& w7_workload() {
  static Workload w = [] {
    Workload w;
    w.id = "W7_dither";
    w.title = "W7 dither";
    w.metrics = {{"Mpixel/s", double(kPixels) / 1e6, true}};
    // The picture's mean is 127.0 of 255: about half the pixels end up white.
    w.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      const double white = double(coverage) / double(kPixels);
      if (white > 0.48 && white < 0.52) return {};
      char buf[96];
      std::snprintf(buf, sizeof buf, "%.4f of the pixels are white, expected about 0.498", white);
      return buf;
    };
    w.goals = {{"naive-cpp-ref", 1.0}};
    return w;
  }();
  return w;
}

}  // namespace

void register_dither_cases() {
  const Workload& w = w7_workload();
  add_case(w, "rastrum", [] { return std::make_unique<RastrumGray>(); });
  add_case(w, "naive-cpp-ref", [] { return std::make_unique<NaiveReference>(); });
  add_case(w, "rastrum-rgba-path", [] { return std::make_unique<RastrumRgba>(); });
}

}  // namespace rastrum_bench
