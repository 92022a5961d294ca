#include "harness.hpp"

namespace rastrum_bench {

void register_clip_line_cases() {}

}  // namespace rastrum_bench
