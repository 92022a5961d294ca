// The CIE 1931 chromaticity diagram with the sRGB (black), Adobe RGB (white) and Rec. 2020
// (magenta) triangles and the D65 white, as drawn by `rastrum color diagram --gamut
// srgb,adobe-rgb,rec2020`. Writes the PNG to the path given, or to chromaticity.png.
#include <cstdio>
#include <string>

#include "rastrum/color/cie.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/plot/chromaticity_diagram.hpp"

using namespace rastrum;

int main(int argc, char** argv) {
  const std::string output = argc > 1 ? argv[1] : "chromaticity.png";
  plot::DiagramOptions options;
  options.gamuts = {color::srgb_gamut(), color::adobe_rgb_gamut(), color::rec2020_gamut()};
  auto image = plot::chromaticity_diagram(options);
  if (!image) {
    std::fprintf(stderr, "%s\n", image.error().message.c_str());
    return 1;
  }
  if (auto written = io::write_png(*image, output); !written) {
    std::fprintf(stderr, "%s\n", written.message().c_str());
    return 1;
  }
  return 0;
}
