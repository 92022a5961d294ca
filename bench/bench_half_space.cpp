#include "harness.hpp"

namespace rastrum_bench {

void register_half_space_cases() {}

}  // namespace rastrum_bench
