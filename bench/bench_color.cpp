// W6 (8-bit sRGB to float CIE Lab, D65) through rastrum, OpenCV, Little CMS and a plain
// C++ loop. Two workloads: one thread (every anchor) and two threads (rastrum and OpenCV).
//
// Every library writes into the same preallocated 4096 x 4096 x 3 float buffer; after a
// library's runs its output is compared, on every 4th pixel, with the double-precision path
// of rastrum's colour models (max |dL|, |da|, |db| as counters, with the mean a* that shows
// Little CMS's D50 detour). rastrum's own output must stay within 1e-4.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rastrum/color/lab_image.hpp"
#include "rastrum/color/models.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/imgproc.hpp>
#endif
#ifdef RASTRUM_HAVE_LCMS2
#include <lcms2.h>
#endif

namespace rastrum_bench {
namespace {

constexpr std::size_t kPixels = std::size_t(kW6Side) * kW6Side;
constexpr double kRastrumTolerance = 1e-4;

const std::vector<std::uint8_t>& w6() {
  static const std::vector<std::uint8_t> v = w6_rgb();
  return v;
}

// The one Lab buffer that every library writes (each run overwrites all of it).
std::span<float> shared_lab() {
  static std::vector<float> lab(3 * kPixels);
  return lab;
}

// The largest deviations of a library's output from the double path, over every
// kAccuracyStride-th pixel of the image (a random sample of colours, since W6's are random;
// the unit tests check rastrum on all 2^24 colours).
constexpr std::size_t kAccuracyStride = 4;
struct Accuracy {
  double max_l = 0, max_a = 0, max_b = 0, mean_a = 0;
  bool finite = true;
};

Accuracy measure_accuracy(std::span<const float> lab) {
  std::array<double, 256> linear{};
  for (int k = 0; k < 256; ++k)
    linear[k] = rastrum::color::srgb_decode(k / 255.0);
  const std::vector<std::uint8_t>& rgb = w6();
  Accuracy acc;
  double sum_a = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < kPixels; i += kAccuracyStride, ++count) {
    const rastrum::color::Triple want =
        rastrum::color::xyz_to_lab(rastrum::color::linear_rgb_to_xyz(
            {linear[rgb[3 * i]], linear[rgb[3 * i + 1]], linear[rgb[3 * i + 2]]}));
    const double dl = std::abs(lab[3 * i] - want[0]);
    const double da = std::abs(lab[3 * i + 1] - want[1]);
    const double db = std::abs(lab[3 * i + 2] - want[2]);
    acc.finite = acc.finite && std::isfinite(dl + da + db);
    acc.max_l = std::max(acc.max_l, dl);
    acc.max_a = std::max(acc.max_a, da);
    acc.max_b = std::max(acc.max_b, db);
    sum_a += lab[3 * i + 1];
  }
  acc.mean_a = sum_a / double(count);
  return acc;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// A W6 drawing: run() converts w6() into shared_lab(). The accuracy of the output is
// measured once, after the first repetition, and reported with every one.
class LabDrawing : public Drawing {
 public:
  // The input generated and the output allocated before anything is timed.
  LabDrawing() {
    (void)w6();
    (void)shared_lab();
  }
  // Pixels with a lightness above 0: all but the black ones (about one in 2^24).
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    const std::span<const float> lab = shared_lab();
    for (std::size_t i = 0; i < kPixels; ++i)
      n += lab[3 * i] > 0.0f;
    return n;
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    if (!accuracy_) accuracy_ = std::make_unique<Accuracy>(measure_accuracy(shared_lab()));
    std::vector<std::pair<std::string, double>> out = {{"max_dL", accuracy_->max_l},
                                                       {"max_da", accuracy_->max_a},
                                                       {"max_db", accuracy_->max_b},
                                                       {"mean_a", accuracy_->mean_a}};
    for (const auto& extra : more_counters())
      out.push_back(extra);
    return out;
  }
  std::string check() const override {
    if (!error_.empty()) return error_;
    if (!accuracy_) return {};
    if (!accuracy_->finite) return "output holds non-finite values";
    const double bound = tolerance();
    if (accuracy_->max_l > bound || accuracy_->max_a > bound || accuracy_->max_b > bound) {
      return format("max |dL| %.3g, |da| %.3g, |db| %.3g from the double path", accuracy_->max_l,
                    accuracy_->max_a, accuracy_->max_b) +
             format(", more than %g", bound);
    }
    return {};
  }

 protected:
  // How far this library may stray from the double path and still be sane: 1e-4 for
  // rastrum; for the others a sanity bound only: Little CMS's D50 detour moves a* of
  // saturated colours by up to about 12.
  virtual double tolerance() const { return 25.0; }
  virtual std::vector<std::pair<std::string, double>> more_counters() { return {}; }
  std::string error_;

 private:
  std::unique_ptr<Accuracy> accuracy_;
};

const Workload& w6_workload(int threads) {
  auto make = [](int n) {
    Workload x;
    x.id = "W6_lab_t" + std::to_string(n);
    x.title = "W6 Lab t" + std::to_string(n);
    x.metrics = {{"Mpixel/s", double(kPixels) * 1e-6, true}};
    x.goals = {{"opencv-u8->f32+cvtColor-t" + std::to_string(n), 1.0}};
    x.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      if (coverage + 16 < kPixels) {
        return format("only %.0f of %.0f pixels have L* > 0", double(coverage), double(kPixels));
      }
      return {};
    };
    return x;
  };
  static const Workload one = make(1), two = make(2);
  return threads == 1 ? one : two;
}

// ---------------------------------------------------------------------------------------
// rastrum

class RastrumLab : public LabDrawing {
 public:
  explicit RastrumLab(int threads) { options_.threads = threads; }
  void run() override {
    const rastrum::Status s = rastrum::color::srgb8_to_lab(w6(), shared_lab(), options_);
    if (!s.ok()) [[unlikely]] {
      error_ = "srgb8_to_lab failed: " + s.message();
    }
  }

 protected:
  double tolerance() const override { return kRastrumTolerance; }

 private:
  rastrum::color::LabConvertOptions options_;
};

// ---------------------------------------------------------------------------------------
// The plain loop: a 256-entry decode table, the 3x3 matrix, std::cbrt, all in float.

class NaiveLab : public LabDrawing {
 public:
  NaiveLab() {
    const rastrum::color::Matrix3& m = rastrum::color::linear_rgb_to_xyz_matrix();
    const rastrum::color::Triple white = rastrum::color::white_xyz();
    for (int k = 0; k < 256; ++k)
      decode_[k] = float(rastrum::color::srgb_decode(k / 255.0));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        matrix_[i][j] = float(m[i][j] / white[i]);
  }
  void run() override {
    const std::uint8_t* rgb = w6().data();
    float* lab = shared_lab().data();
    const float eps = 216.0f / 24389.0f, kappa = 24389.0f / 27.0f;
    auto f = [&](float t) { return t > eps ? std::cbrt(t) : (kappa * t + 16.0f) / 116.0f; };
    for (std::size_t i = 0; i < kPixels; ++i) {
      const float r = decode_[rgb[3 * i]], g = decode_[rgb[3 * i + 1]], b = decode_[rgb[3 * i + 2]];
      const float fx = f(matrix_[0][0] * r + matrix_[0][1] * g + matrix_[0][2] * b);
      const float fy = f(matrix_[1][0] * r + matrix_[1][1] * g + matrix_[1][2] * b);
      const float fz = f(matrix_[2][0] * r + matrix_[2][1] * g + matrix_[2][2] * b);
      lab[3 * i] = 116.0f * fy - 16.0f;
      lab[3 * i + 1] = 500.0f * (fx - fy);
      lab[3 * i + 2] = 200.0f * (fy - fz);
    }
  }

 private:
  float decode_[256];
  float matrix_[3][3];
};

// ---------------------------------------------------------------------------------------
// OpenCV: cvtColor(COLOR_RGB2Lab) on CV_32FC3 in [0, 1]; with or without the 8-bit to
// float convertTo inside the timed part. The threads are set before every run, since the
// other OpenCV cases set their own.

#ifdef RASTRUM_HAVE_OPENCV
cv::Mat& shared_float_input() {
  static cv::Mat m;
  return m;
}

class OpenCvLab : public LabDrawing {
 public:
  OpenCvLab(int threads, bool convert_in_timed)
      : threads_(threads),
        convert_in_timed_(convert_in_timed),
        rgb_(kW6Side, kW6Side, CV_8UC3, const_cast<std::uint8_t*>(w6().data())),
        lab_(kW6Side, kW6Side, CV_32FC3, shared_lab().data()) {
    // Both cases write the same values here, so they can share the float image.
    rgb_.convertTo(shared_float_input(), CV_32FC3, 1.0 / 255.0);
  }
  void run() override {
    if (cv::getNumThreads() != threads_) cv::setNumThreads(threads_);
    cv::Mat& input = shared_float_input();
    if (convert_in_timed_) rgb_.convertTo(input, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(input, lab_, cv::COLOR_RGB2Lab);
    if (lab_.data != reinterpret_cast<uchar*>(shared_lab().data())) [[unlikely]] {
      error_ = "cvtColor reallocated its output";
    }
  }

 private:
  int threads_;
  bool convert_in_timed_;
  cv::Mat rgb_;  // a view of w6()
  cv::Mat lab_;  // a view of shared_lab()
};
#endif

// ---------------------------------------------------------------------------------------
// Little CMS: built-in sRGB to a D65 Lab v4 profile, relative colorimetric, one
// cmsDoTransform over the image. Creating the transform is not timed (create_time).

#ifdef RASTRUM_HAVE_LCMS2
class LcmsLab : public LabDrawing {
 public:
  explicit LcmsLab(cmsUInt32Number flags) {
    const auto t0 = std::chrono::steady_clock::now();
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    const cmsCIExyY d65 = {0.3127, 0.3290, 1.0};
    cmsHPROFILE lab = cmsCreateLab4Profile(&d65);
    if (srgb && lab) {
      transform_ = cmsCreateTransform(srgb, TYPE_RGB_8, lab, TYPE_Lab_FLT,
                                      INTENT_RELATIVE_COLORIMETRIC, flags);
    }
    create_ms_ = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (srgb) cmsCloseProfile(srgb);
    if (lab) cmsCloseProfile(lab);
    if (!transform_) error_ = "cmsCreateTransform failed";
  }
  ~LcmsLab() override {
    if (transform_) cmsDeleteTransform(transform_);
  }
  LcmsLab(const LcmsLab&) = delete;
  LcmsLab& operator=(const LcmsLab&) = delete;
  void run() override {
    if (transform_) {
      cmsDoTransform(transform_, w6().data(), shared_lab().data(),
                     static_cast<cmsUInt32Number>(kPixels));
    }
  }

 protected:
  std::vector<std::pair<std::string, double>> more_counters() override {
    return {{"create_time_ms", create_ms_}};
  }

 private:
  cmsHTRANSFORM transform_ = nullptr;
  double create_ms_ = 0;
};
#endif

}  // namespace

void register_color_cases() {
  for (int threads : {1, 2}) {
    const Workload& w = w6_workload(threads);
    add_case(w, "rastrum", [threads] { return std::make_unique<RastrumLab>(threads); });
#ifdef RASTRUM_HAVE_OPENCV
    const std::string t = "-t" + std::to_string(threads);
    add_case(w, "opencv-cvtColor-f32in" + t,
             [threads] { return std::make_unique<OpenCvLab>(threads, false); });
    add_case(w, "opencv-u8->f32+cvtColor" + t,
             [threads] { return std::make_unique<OpenCvLab>(threads, true); });
#endif
  }
  const Workload& w1 = w6_workload(1);
#ifdef RASTRUM_HAVE_LCMS2
  add_case(w1, "lcms2", [] { return std::make_unique<LcmsLab>(0); });
  add_case(w1, "lcms2-NOOPTIMIZE", [] { return std::make_unique<LcmsLab>(cmsFLAGS_NOOPTIMIZE); });
  note_anchor("lcms2: Little CMS " + std::to_string(LCMS_VERSION / 1000) + "." +
              std::to_string(LCMS_VERSION / 10 % 100) +
              " (sRGB -> Lab v4 D65, TYPE_RGB_8 -> TYPE_Lab_FLT, relative colorimetric)");
#else
  note_anchor("lcms2: NOT BUILT (Little CMS not found or switched off at configure time)");
#endif
  add_case(w1, "naive-cpp-ref", [] { return std::make_unique<NaiveLab>(); });
  note_anchor(std::string("W6: rastrum srgb8_to_lab on ") +
              std::string(rastrum::color::lab_simd_name(rastrum::color::LabSimd::best)));
}

}  // namespace rastrum_bench
