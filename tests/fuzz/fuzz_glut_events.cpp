// GLUT's input script and output pattern parsers: any bytes give events or an error, never
// a crash; accepted scripts are sorted by frame with every value in its documented range.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "glut/config_p.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto events = rastrum::glut::parse_event_script(text, "fuzz");
  if (events) {
    int previous = 0;
    for (const auto& event : *events) {
      if (event.frame < previous || event.frame >= 10'000'000 || event.window < 0) std::abort();
      if (event.kind == rastrum::glut::EventKind::reshape &&
          (event.x < 1 || event.y < 1 || event.x > 16384 || event.y > 16384))
        std::abort();
      previous = event.frame;
    }
  }
  auto pattern = rastrum::glut::parse_output_pattern(text);
  if (pattern) {
    const std::string name = pattern->file_name(12345, 2);
    if (name.find("12345") == std::string::npos) std::abort();
  }
  return 0;
}
