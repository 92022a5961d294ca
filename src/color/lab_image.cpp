#include "rastrum/color/lab_image.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "rastrum/color/lab8.hpp"
#include "rastrum/color/models.hpp"

// The kernel is written once with the vector extensions that GCC (12 on) and clang share
// and compiled twice, for AVX2 and for the SSE2 baseline. Only correctly rounded IEEE
// operations are used (no fused multiply-add: the build compiles this file with
// -ffp-contract=off), in the same order on both paths, so both give the same bits.

// The helpers below pass 32-byte vectors by value; they are internal and always inlined,
// so the calling convention that GCC warns about never applies. (GCC reports it at the end
// of the file, so the setting holds for the whole file.)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rastrum::color {
namespace {

using V4d = double __attribute__((vector_size(32)));
using V4f = float __attribute__((vector_size(16)));
using V4i = std::int32_t __attribute__((vector_size(16)));
using V4l = std::int64_t __attribute__((vector_size(32)));
using V8f = float __attribute__((vector_size(32)));
using V8i = std::int32_t __attribute__((vector_size(32)));

constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;
// The guess of t^(-1/3) from the bits of float t: with t's bits read as an integer (about
// 2^23 (log2 t + 127)), subtracting a third of them from this constant divides the
// exponent by -3. Its worst relative error on [epsilon, 1] is 3.4%; a third-order step in
// float takes that to 4e-4, a second one in double to 7e-11.
constexpr std::int32_t kInverseCbrtMagic = 0x54a23300;

// One channel code's share of X/Xn, Y/Yn and Z/Zn: a pixel's three shares add up to them.
struct alignas(32) Contribution {
  double x = 0, y = 0, z = 0, unused = 0;
};

struct LabTables {
  std::array<Contribution, 256> red, green, blue;
};

const LabTables& lab_tables() {
  static const LabTables tables = [] {
    LabTables t;
    const Matrix3& m = linear_rgb_to_xyz_matrix();
    const Triple white = white_xyz();
    for (int code = 0; code < 256; ++code) {
      const double linear = srgb8_decode(static_cast<std::uint8_t>(code));
      std::array<Contribution, 256>* channels[3] = {&t.red, &t.green, &t.blue};
      for (int c = 0; c < 3; ++c) {
        (*channels[c])[code] = {m[0][c] * linear / white[0], m[1][c] * linear / white[1],
                                m[2][c] * linear / white[2], 0.0};
      }
    }
    return t;
  }();
  return tables;
}

[[gnu::always_inline]] inline V4d splat(double v) {
  return V4d{v, v, v, v};
}

[[gnu::always_inline]] inline V4d load(const Contribution& c) {
  V4d v;
  std::memcpy(&v, &c, sizeof v);
  return v;
}

// Lane by lane `when ? a : b`, on the bits (GCC lowers a vector ?: of 32-byte vectors to
// scalar code when only SSE2 is there).
[[gnu::always_inline]] inline V4d select(V4l when, V4d a, V4d b) {
  const V4l bits = (std::bit_cast<V4l>(a) & when) | (std::bit_cast<V4l>(b) & ~when);
  return std::bit_cast<V4d>(bits);
}

// Pixels per step of the kernel.
constexpr std::size_t kGroup = 8;

// t^(-1/3) of eight values (two vectors of four, already at least epsilon) to a relative
// error of 4e-4, in float: the guess from the bits, then one third-order step (below).
[[gnu::always_inline]] inline V8f inverse_cbrt_estimate(V4d low, V4d high) {
  const V8f t = __builtin_shufflevector(__builtin_convertvector(low, V4f),
                                        __builtin_convertvector(high, V4f), 0, 1, 2, 3, 4, 5, 6, 7);
  const V8i bits = std::bit_cast<V8i>(t);
  // A third of the bits, through float: exact enough for a first guess.
  const V8i third =
      __builtin_convertvector(__builtin_convertvector(bits, V8f) * (1.0f / 3.0f), V8i);
  const V8i guess_bits = kInverseCbrtMagic - third;
  const V8f y = std::bit_cast<V8f>(guess_bits);
  const V8f e = 1.0f - t * (y * y * y);
  return y + (y * e) * (1.0f / 3.0f + e * (2.0f / 9.0f));
}

// The CIE function f(t): cbrt(t) above epsilon, (kappa t + 16) / 116 at or below it, from
// t, max(t, epsilon) and the estimate of the latter's t^(-1/3).
[[gnu::always_inline]] inline V4d lab_f(V4d t, V4d clamped, V4f estimate) {
  V4d y = __builtin_convertvector(estimate, V4d);
  // y <- y (1 - e)^(-1/3) with e = 1 - t y^3, the series cut after e^2: the relative error
  // goes from r to about 5 r^3 (here from 4e-4 to 7e-11). No division.
  const V4d e = 1.0 - clamped * (y * y * y);
  y = y + (y * e) * (1.0 / 3.0 + e * (2.0 / 9.0));
  const V4d root = clamped * (y * y);
  const V4d linear = t * (kKappa / 116.0) + 16.0 / 116.0;
  return select(t > splat(kEpsilon), root, linear);
}

// The root is taken of max(t, epsilon), so that black (t = 0) never reaches the guess.
[[gnu::always_inline]] inline V4d at_least_epsilon(V4d t) {
  return select(t > splat(kEpsilon), t, splat(kEpsilon));
}

// The shares of four pixels (`Stride` bytes apart, red first) as X/Xn, Y/Yn, Z/Zn vectors.
template <int Stride>
[[gnu::always_inline]] inline void load_four(const std::uint8_t* src, const LabTables& tables,
                                             V4d& x, V4d& y, V4d& z) {
  V4d share[4];
  for (int k = 0; k < 4; ++k) {
    const std::uint8_t* p = src + k * Stride;
    share[k] = load(tables.red[p[0]]) + load(tables.green[p[1]]) + load(tables.blue[p[2]]);
  }
  // Pixel-major (x, y, z, -) vectors to channel-major ones.
  const V4d xz01 = __builtin_shufflevector(share[0], share[1], 0, 4, 2, 6);
  const V4d xz23 = __builtin_shufflevector(share[2], share[3], 0, 4, 2, 6);
  const V4d y01 = __builtin_shufflevector(share[0], share[1], 1, 5, 3, 7);
  const V4d y23 = __builtin_shufflevector(share[2], share[3], 1, 5, 3, 7);
  x = __builtin_shufflevector(xz01, xz23, 0, 1, 4, 5);
  y = __builtin_shufflevector(y01, y23, 0, 1, 4, 5);
  z = __builtin_shufflevector(xz01, xz23, 2, 3, 6, 7);
}

// f of four pixels' channels to twelve floats L a b L | a b L a | b L a b.
[[gnu::always_inline]] inline void store_four(V4d fx, V4d fy, V4d fz, float* dst) {
  const V4f l = __builtin_convertvector(116.0 * fy - 16.0, V4f);
  const V4f a = __builtin_convertvector(500.0 * (fx - fy), V4f);
  const V4f b = __builtin_convertvector(200.0 * (fy - fz), V4f);
  const V4f la01 = __builtin_shufflevector(l, a, 0, 4, 1, 5);
  const V4f ab12 = __builtin_shufflevector(a, b, 1, 5, 2, 6);
  const V4f la33 = __builtin_shufflevector(l, a, 3, 7, 3, 7);
  const V4f out0 = __builtin_shufflevector(la01, b, 0, 1, 4, 2);
  const V4f out1 = __builtin_shufflevector(ab12, l, 0, 1, 6, 2);
  const V4f out2 = __builtin_shufflevector(b, la33, 2, 4, 5, 3);
  std::memcpy(dst, &out0, sizeof out0);
  std::memcpy(dst + 4, &out1, sizeof out1);
  std::memcpy(dst + 8, &out2, sizeof out2);
}

[[gnu::always_inline]] inline V4f low_half(V8f v) {
  return __builtin_shufflevector(v, v, 0, 1, 2, 3);
}
[[gnu::always_inline]] inline V4f high_half(V8f v) {
  return __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

// Eight pixels to 24 floats. Every lane sees the same operations, so a pixel's result does
// not depend on its neighbours or its place in the group.
template <int Stride>
[[gnu::always_inline]] inline void convert_eight(const std::uint8_t* src, float* dst,
                                                 const LabTables& tables) {
  V4d x0, y0, z0, x1, y1, z1;
  load_four<Stride>(src, tables, x0, y0, z0);
  load_four<Stride>(src + 4 * Stride, tables, x1, y1, z1);
  const V4d cx0 = at_least_epsilon(x0), cy0 = at_least_epsilon(y0), cz0 = at_least_epsilon(z0);
  const V4d cx1 = at_least_epsilon(x1), cy1 = at_least_epsilon(y1), cz1 = at_least_epsilon(z1);
  const V8f ex = inverse_cbrt_estimate(cx0, cx1);
  const V8f ey = inverse_cbrt_estimate(cy0, cy1);
  const V8f ez = inverse_cbrt_estimate(cz0, cz1);
  store_four(lab_f(x0, cx0, low_half(ex)), lab_f(y0, cy0, low_half(ey)),
             lab_f(z0, cz0, low_half(ez)), dst);
  store_four(lab_f(x1, cx1, high_half(ex)), lab_f(y1, cy1, high_half(ey)),
             lab_f(z1, cz1, high_half(ez)), dst + 12);
}

template <int Stride>
[[gnu::always_inline]] inline void convert_groups(const std::uint8_t* src, float* dst,
                                                  std::size_t groups, const LabTables& tables) {
  for (std::size_t g = 0; g < groups; ++g)
    convert_eight<Stride>(src + g * kGroup * Stride, dst + g * kGroup * 3, tables);
}

using GroupsKernel = void (*)(const std::uint8_t*, float*, std::size_t, const LabTables&);

void groups_rgb_baseline(const std::uint8_t* src, float* dst, std::size_t groups,
                         const LabTables& tables) {
  convert_groups<3>(src, dst, groups, tables);
}
void groups_rgba_baseline(const std::uint8_t* src, float* dst, std::size_t groups,
                          const LabTables& tables) {
  convert_groups<4>(src, dst, groups, tables);
}

#if defined(__x86_64__) || defined(__i386__)
#define RASTRUM_LAB_HAS_AVX2_PATH 1
[[gnu::target("avx2")]] void groups_rgb_avx2(const std::uint8_t* src, float* dst,
                                             std::size_t groups, const LabTables& tables) {
  convert_groups<3>(src, dst, groups, tables);
}
[[gnu::target("avx2")]] void groups_rgba_avx2(const std::uint8_t* src, float* dst,
                                              std::size_t groups, const LabTables& tables) {
  convert_groups<4>(src, dst, groups, tables);
}
bool cpu_has_avx2() {
  return __builtin_cpu_supports("avx2");
}
#else
#define RASTRUM_LAB_HAS_AVX2_PATH 0
bool cpu_has_avx2() {
  return false;
}
#endif

bool use_avx2(LabSimd simd) {
  return simd == LabSimd::best && cpu_has_avx2();
}

struct Job {
  const std::uint8_t* src = nullptr;
  int stride = 3;  // bytes per source pixel
  float* dst = nullptr;
  std::size_t pixels = 0;
  GroupsKernel kernel = nullptr;
  GroupsKernel packed_kernel = nullptr;  // the stride-3 kernel, for the last pixels
};

// Pixels [first, first + count) of the job; `first` is a multiple of kGroup.
void convert_range(const Job& job, std::size_t first, std::size_t count) {
  const LabTables& tables = lab_tables();
  const std::size_t groups = count / kGroup;
  job.kernel(job.src + first * job.stride, job.dst + first * 3, groups, tables);
  const std::size_t done = groups * kGroup;
  if (done == count) return;
  // The last one to seven pixels go through the same kernel from a padded copy, so they
  // get the same bits as they would inside a group.
  std::array<std::uint8_t, 3 * kGroup> rgb{};
  std::array<float, 3 * kGroup> lab{};
  const std::size_t rest = count - done;
  for (std::size_t k = 0; k < rest; ++k) {
    const std::uint8_t* p = job.src + (first + done + k) * job.stride;
    rgb[3 * k] = p[0];
    rgb[3 * k + 1] = p[1];
    rgb[3 * k + 2] = p[2];
  }
  job.packed_kernel(rgb.data(), lab.data(), 1, tables);
  std::copy_n(lab.begin(), 3 * rest, job.dst + (first + done) * 3);
}

// Below this many pixels per thread, starting a thread costs more than it saves.
constexpr std::size_t kMinPixelsPerThread = std::size_t{1} << 14;

int worker_count(int requested, std::size_t pixels) {
  int threads = requested;
  if (threads == 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, kLabMaxThreads);
  const std::size_t useful = std::max<std::size_t>(1, pixels / kMinPixelsPerThread);
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), useful));
}

void run_job(const Job& job, int threads) {
  const std::size_t groups = job.pixels / kGroup;
  // Chunk k holds groups [k G / n, (k + 1) G / n); the last chunk also takes the tail.
  auto chunk_start = [&](int k) { return groups * static_cast<std::size_t>(k) / threads * kGroup; };
  auto run_chunk = [&](int k) {
    const std::size_t first = chunk_start(k);
    const std::size_t end = k + 1 == threads ? job.pixels : chunk_start(k + 1);
    convert_range(job, first, end - first);
  };
  std::vector<std::thread> workers;
  int next = 1;  // chunk 0 runs on the calling thread
  try {
    workers.reserve(static_cast<std::size_t>(threads - 1));
    for (; next < threads; ++next)
      workers.emplace_back(run_chunk, next);
  } catch (...) {
    // No more threads to be had: the calling thread does the chunks that none took.
  }
  for (int k = next; k < threads; ++k)
    run_chunk(k);
  run_chunk(0);
  for (std::thread& w : workers)
    w.join();
}

Status validate(std::size_t pixels, std::size_t lab_size, const LabConvertOptions& options) {
  if (options.threads < 0)
    return make_error("thread count " + std::to_string(options.threads) + " is negative");
  if (lab_size / 3 != pixels || lab_size % 3 != 0)
    return make_error("Lab buffer has " + std::to_string(lab_size) + " floats, " +
                      std::to_string(pixels) + " pixels need " + std::to_string(3 * pixels));
  return {};
}

}  // namespace

Status srgb8_to_lab(std::span<const std::uint8_t> rgb, std::span<float> lab,
                    const LabConvertOptions& options) {
  if (rgb.size() % 3 != 0)
    return make_error("RGB buffer has " + std::to_string(rgb.size()) +
                      " bytes, not a multiple of 3");
  const std::size_t pixels = rgb.size() / 3;
  if (Status s = validate(pixels, lab.size(), options); !s.ok()) return s;
  if (pixels == 0) return {};
  Job job;
  job.src = rgb.data();
  job.stride = 3;
  job.dst = lab.data();
  job.pixels = pixels;
#if RASTRUM_LAB_HAS_AVX2_PATH
  job.kernel = use_avx2(options.simd) ? groups_rgb_avx2 : groups_rgb_baseline;
#else
  job.kernel = groups_rgb_baseline;
#endif
  job.packed_kernel = job.kernel;
  run_job(job, worker_count(options.threads, pixels));
  return {};
}

Status srgb8_to_lab(const Image& image, std::span<float> lab, const LabConvertOptions& options) {
  const std::span<const Rgba8> pixels = image.pixels();
  if (Status s = validate(pixels.size(), lab.size(), options); !s.ok()) return s;
  if (pixels.empty()) return {};
  Job job;
  // Rgba8 is four bytes, red first (core/color.hpp); bytes may alias any object.
  job.src = reinterpret_cast<const std::uint8_t*>(pixels.data());
  job.stride = 4;
  job.dst = lab.data();
  job.pixels = pixels.size();
#if RASTRUM_LAB_HAS_AVX2_PATH
  const bool avx2 = use_avx2(options.simd);
  job.kernel = avx2 ? groups_rgba_avx2 : groups_rgba_baseline;
  job.packed_kernel = avx2 ? groups_rgb_avx2 : groups_rgb_baseline;
#else
  job.kernel = groups_rgba_baseline;
  job.packed_kernel = groups_rgb_baseline;
#endif
  run_job(job, worker_count(options.threads, pixels.size()));
  return {};
}

std::string_view lab_simd_name(LabSimd simd) {
#if RASTRUM_LAB_HAS_AVX2_PATH
  return use_avx2(simd) ? "avx2" : "sse2";
#else
  (void)simd;
  return "generic";
#endif
}

}  // namespace rastrum::color
