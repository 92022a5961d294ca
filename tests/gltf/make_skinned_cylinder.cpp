// Writes the skinned cylinder (tests/gltf/skinned_cylinder.hpp) as a .gltf file with an
// embedded buffer: make_skinned_cylinder OUTPUT.gltf. examples/scenes/skinned_cylinder.gltf
// was made with it.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "gltf/model_builder.hpp"
#include "gltf/skinned_cylinder.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_skinned_cylinder OUTPUT.gltf\n");
    return 2;
  }
  const std::string text =
      rastrum::gltf::testing::write_model(rastrum::gltf::testing::make_skinned_cylinder(), false);
  std::ofstream out(argv[1], std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    std::fprintf(stderr, "make_skinned_cylinder: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
