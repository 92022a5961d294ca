#include "harness.hpp"

namespace rastrum_bench {

void register_clip_polygon_cases() {}

}  // namespace rastrum_bench
