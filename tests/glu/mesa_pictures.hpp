// The Mesa reference pictures of quadric cases (the reference program run once for all of
// them) and the per-pixel difference count.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "quadric_case.hpp"
#include "reference_process.hpp"
#include "render_scene.hpp"

namespace glu_test {

struct Picture {
  int error = 0;
  std::vector<std::uint8_t> pixels;
};

inline std::vector<Picture> mesa_pictures(const std::string& program,
                                          const std::vector<QuadricCase>& cases) {
  std::string input;
  for (const QuadricCase& q : cases)
    input += glu_test::to_line(q) + "\n";
  std::string error;
  const std::string output = run_reference(program, input, error);
  EXPECT_TRUE(error.empty()) << error;
  const std::size_t picture_bytes =
      std::size_t(glu_test::kPictureSize) * glu_test::kPictureSize * 4;
  std::vector<Picture> pictures;
  for (std::size_t offset = 0; offset + 4 + picture_bytes <= output.size();
       offset += 4 + picture_bytes) {
    Picture picture;
    const auto* bytes = reinterpret_cast<const unsigned char*>(output.data() + offset);
    picture.error = int(bytes[0] | bytes[1] << 8 | bytes[2] << 16 | std::uint32_t(bytes[3]) << 24);
    picture.pixels.assign(bytes + 4, bytes + 4 + picture_bytes);
    pictures.push_back(std::move(picture));
  }
  return pictures;
}

inline std::size_t differing_pixels(const std::vector<std::uint8_t>& a,
                                    const std::vector<std::uint8_t>& b) {
  std::size_t count = 0;
  for (std::size_t k = 0; k + 4 <= a.size() && k + 4 <= b.size(); k += 4)
    if (std::memcmp(&a[k], &b[k], 4) != 0) ++count;
  return count;
}

}  // namespace glu_test
