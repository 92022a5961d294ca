// gl_image_compare A.png B.png [--alpha] [--diff-out D.png]
// Prints one line: pixels, over1, over8, unexplained and max difference, as key=value pairs.
// Exit status 0 when compared, 2 when an image cannot be read or the sizes differ.
#include <cstdio>
#include <string>
#include <vector>

#include "image_compare.hpp"
#include "rastrum/io/png.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: gl_image_compare A.png B.png [--alpha] [--diff-out D.png]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rastrum;
  std::vector<std::string> files;
  std::string diff_out;
  gl_conformance::CompareOptions options;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--alpha") {
      options.compare_alpha = true;
    } else if (arg == "--diff-out" && k + 1 < argc) {
      diff_out = argv[++k];
    } else if (!arg.empty() && arg[0] == '-') {
      return usage();
    } else {
      files.push_back(arg);
    }
  }
  if (files.size() != 2) return usage();
  Result<Image> a = io::read_png(files[0]);
  Result<Image> b = io::read_png(files[1]);
  if (!a || !b) {
    std::fprintf(stderr, "gl_image_compare: %s\n", (!a ? a.error() : b.error()).message.c_str());
    return 2;
  }
  Result<gl_conformance::CompareStats> stats = gl_conformance::compare_images(*a, *b, options);
  if (!stats) {
    std::fprintf(stderr, "gl_image_compare: %s\n", stats.error().message.c_str());
    return 2;
  }
  std::printf("pixels=%lld over1=%lld over8=%lld unexplained=%lld max=%d\n",
              static_cast<long long>(stats->pixels), static_cast<long long>(stats->over_1),
              static_cast<long long>(stats->over_8), static_cast<long long>(stats->unexplained),
              stats->max_difference);
  if (!diff_out.empty()) {
    Result<Image> picture = gl_conformance::difference_image(*a, *b, options);
    if (!picture) {
      std::fprintf(stderr, "gl_image_compare: %s\n", picture.error().message.c_str());
      return 2;
    }
    if (Status written = io::write_png(*picture, diff_out); !written) {
      std::fprintf(stderr, "gl_image_compare: %s\n", written.message().c_str());
      return 2;
    }
  }
  return 0;
}
