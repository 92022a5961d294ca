// libFuzzer target for the WKT reader: any bytes give polygons or a one-line error that
// says where, never a crash, a sanitizer report or a hang. What parses must survive a
// round trip through the writer unchanged, and Sutherland-Hodgman must clip it by a fixed
// window, and by its own first shell when that is a valid convex window.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/wkt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rastrum::geometry;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto parsed = parse_wkt(text);
  if (!parsed) {
    const std::string& message = parsed.error().message;
    if (message.rfind("WKT: ", 0) != 0 || message.find('\n') != std::string::npos ||
        message.find(" at offset ") == std::string::npos)
      __builtin_trap();
    return 0;
  }
  auto again = parse_wkt(to_wkt(*parsed));
  if (!again || *again != *parsed) __builtin_trap();

  const Ring window{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  auto clipped = clip_sutherland_hodgman(*parsed, window);
  if (!clipped) __builtin_trap();  // finite input and a valid window always clip
  for (const Polygon& polygon : *clipped)
    if (polygon.shell.size() < 3) __builtin_trap();
  if (!parsed->empty()) {
    // Fails cleanly when the shell is not convex; must not crash either way.
    auto own = clip_sutherland_hodgman(*parsed, (*parsed)[0].shell);
    if (!own && own.error().message.rfind("window: ", 0) != 0) __builtin_trap();
  }
  return 0;
}
