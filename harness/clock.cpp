#include "omnitopo/harness/clock.h"

#include <chrono>

namespace omnitopo::harness {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace omnitopo::harness
