#include "harness.hpp"

namespace rastrum_bench {

void register_fill_cases() {}

}  // namespace rastrum_bench
