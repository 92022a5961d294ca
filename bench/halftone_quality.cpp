// rastrum_halftone_quality: how close each black-and-white method comes to its source once
// the eye's blur is modelled. Every method of the halftone module, and ImageMagick's
// dithers beside them, reduce the same synthetic grey images (test_images.hpp) to 1 bit;
// source and output are blurred by the same Gaussian (sigma 1.5, borders reflected) and
// compared by PSNR = 10 log10(peak^2 / MSE). Three tables: PSNR in code values (peak 255),
// PSNR in linear light (sRGB decoded, peak 1: what a display actually mixes), and the shift
// of the mean tone.
//
//   rastrum_halftone_quality [--size N] [--pictures DIR] [--convert PROGRAM] [--no-imagemagick]
//
// The tables go to stdout as Markdown. --pictures writes the test images and a sheet of
// crops of every method into DIR. The blur is this file's own separable filter; when
// OpenCV is built in, cv::GaussianBlur computes it again and the two must agree.
#include <stdlib.h>  // mkdtemp
#include <unistd.h>  // access

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rastrum/halftone/dither.hpp"
#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/io/png.hpp"
#include "test_images.hpp"

#ifdef RASTRUM_HAVE_OPENCV
#include <opencv2/imgproc.hpp>
#endif

namespace ht = rastrum::halftone;
using rastrum::Image;
using rastrum::Status;

namespace {

constexpr double kSigma = 1.5;
constexpr int kRadius = 6;  // ceil(4 sigma): OpenCV's kernel size for doubles, 2 * 6 + 1

// A grey plane of doubles, row 0 the top row as displayed.
struct Plane {
  int width = 0;
  int height = 0;
  std::vector<double> v;
  double& at(int x, int y) { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  double at(int x, int y) const { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// IEC 61966-2-1, written out here so that the measurement does not lean on the library.
double srgb_to_linear(double code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The red channel of every pixel (the images are grey), mapped by `f` through a table.
Plane to_plane(const Image& image, const std::function<double(double)>& f) {
  std::array<double, 256> table;
  for (int c = 0; c < 256; ++c)
    table[std::size_t(c)] = f(c);
  Plane p{image.width(), image.height(), {}};
  p.v.resize(std::size_t(p.width) * std::size_t(p.height));
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      p.at(x, y) = table[image.at(x, p.height - 1 - y).r];
  return p;
}

std::vector<double> gaussian_weights() {
  std::vector<double> w(2 * kRadius + 1);
  double sum = 0;
  for (int k = -kRadius; k <= kRadius; ++k) {
    w[std::size_t(k + kRadius)] = std::exp(-double(k * k) / (2 * kSigma * kSigma));
    sum += w[std::size_t(k + kRadius)];
  }
  for (double& x : w)
    x /= sum;
  return w;
}

// Reflection that repeats the edge pixel (OpenCV's BORDER_REFLECT: fedcba|abcdef|fedcba).
int reflect(int i, int n) {
  while (i < 0 || i >= n)
    i = i < 0 ? -i - 1 : 2 * n - i - 1;
  return i;
}

// Separable: along each row through a reflected copy of it, then down the columns a whole
// row at a time (so the inner loop runs along memory).
Plane blur(const Plane& in) {
  const std::vector<double> w = gaussian_weights();
  Plane rows = in;
  std::vector<double> padded(std::size_t(in.width + 2 * kRadius));
  for (int y = 0; y < in.height; ++y) {
    for (int x = -kRadius; x < in.width + kRadius; ++x)
      padded[std::size_t(x + kRadius)] = in.at(reflect(x, in.width), y);
    for (int x = 0; x < in.width; ++x) {
      double s = 0;
      for (int k = 0; k <= 2 * kRadius; ++k)
        s += w[std::size_t(k)] * padded[std::size_t(x + k)];
      rows.at(x, y) = s;
    }
  }
  Plane out{in.width, in.height, std::vector<double>(in.v.size(), 0.0)};
  for (int y = 0; y < in.height; ++y) {
    double* target = &out.at(0, y);
    for (int k = -kRadius; k <= kRadius; ++k) {
      const double weight = w[std::size_t(k + kRadius)];
      const double* source = &rows.at(0, reflect(y + k, in.height));
      for (int x = 0; x < in.width; ++x)
        target[x] += weight * source[x];
    }
  }
  return out;
}

#ifdef RASTRUM_HAVE_OPENCV
Plane opencv_blur(const Plane& in) {
  cv::Mat src(in.height, in.width, CV_64F, const_cast<double*>(in.v.data()));
  cv::Mat dst;
  cv::GaussianBlur(src, dst, cv::Size(2 * kRadius + 1, 2 * kRadius + 1), kSigma, kSigma,
                   cv::BORDER_REFLECT);
  Plane out = in;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      out.at(x, y) = dst.at<double>(y, x);
  return out;
}
#endif

double max_difference(const Plane& a, const Plane& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.v.size(); ++k)
    m = std::max(m, std::abs(a.v[k] - b.v[k]));
  return m;
}

double psnr(const Plane& a, const Plane& b, double peak) {
  double sum = 0;
  for (std::size_t k = 0; k < a.v.size(); ++k)
    sum += (a.v[k] - b.v[k]) * (a.v[k] - b.v[k]);
  const double mse = sum / double(a.v.size());
  return mse == 0 ? INFINITY : 10 * std::log10(peak * peak / mse);
}

// ---------------------------------------------------------------------------------------
// PGM out, PBM or PGM back in (binary forms only: what ImageMagick writes).

bool write_pgm(const Image& image, const std::string& path) {
  std::ofstream f(path, std::ios::binary);
  f << "P5\n" << image.width() << ' ' << image.height() << "\n255\n";
  for (int j = image.height() - 1; j >= 0; --j)
    for (int i = 0; i < image.width(); ++i)
      f.put(static_cast<char>(image.at(i, j).r));
  return bool(f);
}

std::optional<Image> read_pnm(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  f >> magic;
  if (magic != "P4" && magic != "P5") return std::nullopt;
  auto number = [&f]() -> long {
    for (;;) {
      f >> std::ws;
      if (f.peek() != '#') break;
      std::string comment;
      std::getline(f, comment);
    }
    long n = -1;
    f >> n;
    return n;
  };
  const long width = number(), height = number();
  const long maxval = magic == "P5" ? number() : 1;
  if (!f || width < 1 || height < 1 || width > rastrum::kMaxImageSide ||
      height > rastrum::kMaxImageSide || maxval != (magic == "P5" ? 255 : 1))
    return std::nullopt;
  f.get();  // the single whitespace before the samples
  Image image = rastrum::Image::create(int(width), int(height)).value();
  const std::size_t row_bytes = magic == "P4" ? std::size_t(width + 7) / 8 : std::size_t(width);
  std::vector<unsigned char> row(row_bytes);
  for (long y = 0; y < height; ++y) {
    if (!f.read(reinterpret_cast<char*>(row.data()), std::streamsize(row_bytes)))
      return std::nullopt;
    for (long x = 0; x < width; ++x) {
      // PBM: a set bit is black.
      const std::uint8_t v = magic == "P4"
                                 ? ((row[std::size_t(x / 8)] >> (7 - x % 8)) & 1 ? 0 : 255)
                                 : row[std::size_t(x)];
      image.at(int(x), int(height - 1 - y)) = {v, v, v, 255};
    }
  }
  return image;
}

// ---------------------------------------------------------------------------------------
// ImageMagick

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The Debian binary first: another `convert` earlier on PATH may be a wrapper.
std::optional<std::string> find_convert() {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  for (const char* name : {"convert-im6.q16", "convert"}) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const std::string candidate = (dir.empty() ? "." : dir) + "/" + name;
      if (access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return std::nullopt;
}

std::string first_output_line(const std::string& command) {
  std::string line;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, p)) line = buf;
    pclose(p);
  }
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r'))
    line.pop_back();
  return line;
}

struct MagickMethod {
  std::string name;
  std::string options;  // between the input and the output file; BW stands for the palette
  std::string output_extension;
};

// -colors 2 picks two greys of the image's own (not black and white), so it is written as
// PGM and measured as it is; the others are 1-bit and written as PBM.
const std::vector<MagickMethod>& magick_methods() {
  static const std::vector<MagickMethod> methods = {
      {"IM -dither FloydSteinberg -monochrome", "-dither FloydSteinberg -monochrome", "pbm"},
      {"IM -colorspace gray -dither FloydSteinberg -colors 2",
       "-colorspace gray -dither FloydSteinberg -colors 2", "pgm"},
      {"IM -dither FloydSteinberg -remap black/white", "-dither FloydSteinberg -remap BW", "pbm"},
      {"IM -dither Riemersma -remap black/white", "-dither Riemersma -remap BW", "pbm"},
      {"IM -ordered-dither o8x8", "-ordered-dither o8x8", "pbm"},
      {"IM -ordered-dither h4x4a", "-ordered-dither h4x4a", "pbm"},
  };
  return methods;
}

// A private scratch folder, removed when the run ends.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "rastrum-quality-XXXXXX").string();
    if (mkdtemp(tmpl.data())) path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::optional<Image> run_magick(const std::string& convert, const MagickMethod& m,
                                const std::string& input, const std::string& palette,
                                const std::string& output_stem) {
  std::string options = m.options;
  if (const auto at = options.find("BW"); at != std::string::npos)
    options.replace(at, 2, shell_quote(palette));
  const std::string output = output_stem + "." + m.output_extension;
  const std::string command =
      shell_quote(convert) + " " + shell_quote(input) + " " + options + " " + shell_quote(output);
  if (std::system(command.c_str()) != 0) return std::nullopt;
  return read_pnm(output);
}

// ---------------------------------------------------------------------------------------
// The methods of the halftone module, in table order.

struct Method {
  std::string name;
  std::function<Status(Image&)> apply;
};

std::vector<Method> rastrum_methods(const ht::ThresholdMap& blue_noise) {
  std::vector<Method> out;
  out.push_back({"threshold", [](Image& im) { return ht::threshold(im); }});
  for (auto [order, label] : {std::pair{ht::CellOrder::clustered, "clustered"},
                              std::pair{ht::CellOrder::dispersed, "dispersed"},
                              std::pair{ht::CellOrder::random, "random"}}) {
    out.push_back({std::string("halftone 4x4 ") + label,
                   [order](Image& im) { return ht::halftone(im, 4, order); }});
  }
  for (auto [order, label] : {std::pair{ht::CellOrder::clustered, "clustered"},
                              std::pair{ht::CellOrder::dispersed, "dispersed"}}) {
    out.push_back({std::string("diffused halftone 4x4 ") + label + " (FS)", [order](Image& im) {
                     return ht::diffused_halftone(
                         im, 4, order, ht::diffusion_kernel(ht::KernelId::floyd_steinberg));
                   }});
  }
  for (int n : {2, 4, 8, 16}) {
    out.push_back({"bayer " + std::to_string(n) + "x" + std::to_string(n),
                   [n](Image& im) { return ht::ordered_dither(im, ht::bayer_matrix(n).value()); }});
  }
  out.push_back({"random", [](Image& im) { return ht::random_dither(im, 1); }});
  out.push_back({"blue noise 64x64",
                 [&blue_noise](Image& im) { return ht::ordered_dither(im, blue_noise); }});
  for (const ht::DiffusionKernel& k : ht::diffusion_kernels()) {
    for (bool serpentine : {false, true}) {
      out.push_back(
          {std::string(k.name) + (serpentine ? " serpentine" : ""), [&k, serpentine](Image& im) {
             return ht::error_diffuse(im, k, {2, serpentine, false});
           }});
    }
  }
  for (const ht::DiffusionKernel& k : ht::diffusion_kernels()) {
    out.push_back({std::string(k.name) + " serpentine, linear light", [&k](Image& im) {
                     return ht::error_diffuse(im, k, {2, true, true});
                   }});
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Measurement and output

struct Row {
  std::string name;
  std::vector<double> psnr_code;    // per test image, dB
  std::vector<double> psnr_linear;  // per test image, dB
  std::vector<double> mean_shift;   // per test image: output mean - source mean, code values
  std::set<int> values;             // the output values seen over all test images
  std::optional<Image> crop_source_output;
};

// Compares one output with its source; also records how far the OpenCV blur strays from ours.
class Meter {
 public:
  explicit Meter(const std::vector<rastrum_bench::TestImage>& images) {
    for (const auto& t : images) {
      code_.push_back(blurred(to_plane(t.image, [](double v) { return v; })));
      linear_.push_back(blurred(to_plane(t.image, srgb_to_linear)));
      means_.push_back(mean_grey(t.image));
    }
  }
  void measure(std::size_t image, const Image& output, Row& row) {
    row.psnr_code.push_back(
        psnr(code_[image], blurred(to_plane(output, [](double v) { return v; })), 255));
    row.psnr_linear.push_back(psnr(linear_[image], blurred(to_plane(output, srgb_to_linear)), 1));
    row.mean_shift.push_back(mean_grey(output) - means_[image]);
    for (rastrum::Rgba8 p : output.pixels())
      row.values.insert(p.r);
  }
  double largest_opencv_difference() const { return opencv_difference_; }

 private:
  Plane blurred(const Plane& p) {
    Plane b = blur(p);
#ifdef RASTRUM_HAVE_OPENCV
    opencv_difference_ = std::max(opencv_difference_, max_difference(b, opencv_blur(p)));
#endif
    return b;
  }
  static double mean_grey(const Image& image) {
    double sum = 0;
    for (rastrum::Rgba8 p : image.pixels())
      sum += p.r;
    return sum / double(image.pixels().size());
  }
  std::vector<Plane> code_, linear_;
  std::vector<double> means_;
  double opencv_difference_ = 0;
};

// One Markdown table: a row per method, a column per test image from `column`, and the count
// of output values last when `with_levels`.
void print_table(const std::vector<Row>& rows, const std::vector<rastrum_bench::TestImage>& images,
                 std::vector<double> Row::*column, const char* format, bool with_levels) {
  std::printf("| method |");
  for (const auto& t : images)
    std::printf(" %s |", t.name.c_str());
  std::printf(with_levels ? " levels |\n|---|" : "\n|---|");
  for (std::size_t k = 0; k < images.size() + (with_levels ? 1 : 0); ++k)
    std::printf("---:|");
  std::printf("\n");
  for (const Row& r : rows) {
    std::printf("| %s |", r.name.c_str());
    for (double v : r.*column) {
      std::printf(" ");
      std::printf(format, v);
      std::printf(" |");
    }
    if (with_levels) std::printf(" %zu |", r.values.size());
    std::printf("\n");
  }
}

constexpr rastrum::Rgba8 kBackground = {96, 96, 110, 255};
constexpr int kGap = 6;

// Copies `src` (rastrum convention) scaled by `zoom` (negative: shrink by box average) with
// its top-left corner at (x0, y0) counted from the sheet's top-left.
void paste(Image& sheet, const Image& src, int x0, int y0, int zoom) {
  const int shrink = zoom < 0 ? -zoom : 1, grow = zoom > 0 ? zoom : 1;
  const int w = src.width() / shrink * grow, h = src.height() / shrink * grow;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int sum = 0;
      for (int b = 0; b < shrink; ++b)
        for (int a = 0; a < shrink; ++a)
          sum += src.at(x / grow * shrink + a, src.height() - 1 - (y / grow * shrink + b)).r;
      const auto v = static_cast<std::uint8_t>((sum + shrink * shrink / 2) / (shrink * shrink));
      sheet.at(x0 + x, sheet.height() - 1 - (y0 + y)) = {v, v, v, 255};
    }
  }
}

// A window of the image (top-left corner (x0, y0) from the top, size x size).
Image crop(const Image& image, int x0, int y0, int size) {
  Image out = rastrum::Image::create(size, size).value();
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      out.at(x, size - 1 - y) = image.at(x0 + x, image.height() - 1 - (y0 + y));
  return out;
}

bool write_sheet(const Image& sheet, const std::string& path) {
  if (Status s = rastrum::io::write_png(sheet, path); !s) {
    std::fprintf(stderr, "rastrum_halftone_quality: %s\n", s.message().c_str());
    return false;
  }
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return true;
}

// The test images side by side at half size.
bool write_test_image_sheet(const std::vector<rastrum_bench::TestImage>& images,
                            const std::string& path) {
  const int side = images[0].image.width() / 2;
  Image sheet = rastrum::Image::create(int(images.size()) * (side + kGap) + kGap, side + 2 * kGap,
                                       kBackground)
                    .value();
  for (std::size_t k = 0; k < images.size(); ++k)
    paste(sheet, images[k].image, kGap + int(k) * (side + kGap), kGap, -2);
  return write_sheet(sheet, path);
}

// The crop of the source, then every method's, magnified, in rows of kColumns.
bool write_crop_sheet(const Image& source, const std::vector<Row>& rows, const std::string& path,
                      int x0, int y0, int size) {
  constexpr int kColumns = 8, kZoom = 2;
  std::vector<Image> panels{crop(source, x0, y0, size)};
  for (const Row& r : rows)
    panels.push_back(crop(*r.crop_source_output, x0, y0, size));
  const int cell = size * kZoom + kGap;
  const int lines = int(panels.size() + kColumns - 1) / kColumns;
  Image sheet =
      rastrum::Image::create(kColumns * cell + kGap, lines * cell + kGap, kBackground).value();
  for (std::size_t k = 0; k < panels.size(); ++k)
    paste(sheet, panels[k], kGap + int(k % kColumns) * cell, kGap + int(k / kColumns) * cell,
          kZoom);
  return write_sheet(sheet, path);
}

}  // namespace

int main(int argc, char** argv) {
  int size = 512;
  std::string pictures;
  std::optional<std::string> convert;
  bool use_magick = true;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--size" && a + 1 < argc) {
      size = std::atoi(argv[++a]);
    } else if (arg == "--pictures" && a + 1 < argc) {
      pictures = argv[++a];
    } else if (arg == "--convert" && a + 1 < argc) {
      convert = argv[++a];
    } else if (arg == "--no-imagemagick") {
      use_magick = false;
    } else {
      std::fprintf(stderr,
                   "usage: rastrum_halftone_quality [--size N] [--pictures DIR] "
                   "[--convert PROGRAM] [--no-imagemagick]\n");
      return 2;
    }
  }
  // The crop window and the blue-noise tile need some room.
  if (size < 160 || size > 4096 || size % 2 != 0) {
    std::fprintf(stderr, "rastrum_halftone_quality: --size must be even, 160..4096\n");
    return 2;
  }
  if (use_magick && !convert) convert = find_convert();
  if (!use_magick) convert.reset();

  const std::vector<rastrum_bench::TestImage> images = rastrum_bench::quality_test_images(size);
  constexpr std::size_t kCropImage = 2;  // blobs: smooth shading and hard edges
  Meter meter(images);
  const ht::ThresholdMap blue_noise = ht::blue_noise_mask(64, 1).value();

  std::vector<Row> rows;
  for (const Method& m : rastrum_methods(blue_noise)) {
    Row row{m.name, {}, {}, {}, {}, {}};
    for (std::size_t k = 0; k < images.size(); ++k) {
      Image out = images[k].image;
      if (Status s = m.apply(out); !s) {
        std::fprintf(stderr, "rastrum_halftone_quality: %s: %s\n", m.name.c_str(),
                     s.message().c_str());
        return 1;
      }
      meter.measure(k, out, row);
      if (k == kCropImage) row.crop_source_output = std::move(out);
    }
    rows.push_back(std::move(row));
  }

  std::string magick_version = "not used";
  if (convert) {
    ScratchDir scratch;
    if (scratch.path().empty()) {
      std::fprintf(stderr, "rastrum_halftone_quality: cannot create a scratch folder\n");
      return 1;
    }
    magick_version = first_output_line(shell_quote(*convert) + " -version");
    const std::string palette = scratch.path() + "/black-white.pgm";
    Image bw = rastrum::Image::create(2, 1).value();
    bw.at(1, 0) = {255, 255, 255, 255};
    if (!write_pgm(bw, palette)) return 1;
    std::vector<std::string> inputs;
    for (const auto& t : images) {
      inputs.push_back(scratch.path() + "/" + t.name + ".pgm");
      if (!write_pgm(t.image, inputs.back())) return 1;
    }
    for (std::size_t m = 0; m < magick_methods().size(); ++m) {
      const MagickMethod& method = magick_methods()[m];
      Row row{method.name, {}, {}, {}, {}, {}};
      for (std::size_t k = 0; k < images.size(); ++k) {
        const std::string stem =
            scratch.path() + "/out-" + std::to_string(m) + "-" + images[k].name;
        std::optional<Image> out = run_magick(*convert, method, inputs[k], palette, stem);
        if (!out || out->width() != size || out->height() != size) {
          std::fprintf(stderr, "rastrum_halftone_quality: %s failed on %s\n", method.name.c_str(),
                       images[k].name.c_str());
          return 1;
        }
        meter.measure(k, *out, row);
        if (k == kCropImage) row.crop_source_output = std::move(out);
      }
      rows.push_back(std::move(row));
    }
  }

  std::printf(
      "Halftone quality: PSNR in dB between the source and the output, both blurred by a\n"
      "Gaussian of sigma %.1f (%d taps, borders reflected); %d x %d grey test images,\n"
      "black-and-white output (\"levels\": output values seen).\n",
      kSigma, 2 * kRadius + 1, size, size);
  std::printf("ImageMagick: %s\n", magick_version.c_str());
#ifdef RASTRUM_HAVE_OPENCV
  const double difference = meter.largest_opencv_difference();
  std::printf("Blur cross-checked against OpenCV cv::GaussianBlur: largest difference %.1e\n",
              difference);
  if (!(difference < 1e-9)) {
    std::fprintf(stderr, "rastrum_halftone_quality: the two blurs disagree\n");
    return 1;
  }
#else
  std::printf("Blur not cross-checked (built without OpenCV)\n");
#endif
  std::printf("\nCode values (peak 255):\n\n");
  print_table(rows, images, &Row::psnr_code, "%.2f", true);
  std::printf("\nLinear light (sRGB decoded, peak 1):\n\n");
  print_table(rows, images, &Row::psnr_linear, "%.2f", false);
  std::printf("\nMean tone: output mean minus source mean, code values:\n\n");
  print_table(rows, images, &Row::mean_shift, "%+.2f", false);

  if (!pictures.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(pictures, ec);
    // A window on the upper-left light disc and the shading around it (scaled with --size).
    const int crop_size = 112, crop_x = 36 * size / 512, crop_y = 60 * size / 512;
    if (!write_test_image_sheet(images, pictures + "/halftone-quality-images.png") ||
        !write_crop_sheet(images[kCropImage].image, rows, pictures + "/halftone-quality-crops.png",
                          crop_x, crop_y, crop_size))
      return 1;
  }
  return 0;
}
