#include "omnitopo/app/report/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "omnitopo/core/contract.h"

namespace omnitopo::report {

double niceStep(double span, int target_count) {
  OMNITOPO_EXPECTS("", std::isfinite(span) && span > 0.0 && target_count >= 1);
  const double raw = span / target_count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  // Relative slack so that span 10 / 5 gives step 2, not 5, despite rounding in raw / decade.
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw * (1.0 - 1e-9)) return m * decade;
  }
  return 10.0 * decade;
}

std::vector<double> niceTicks(AxisRange r, int target_count) {
  OMNITOPO_EXPECTS("", std::isfinite(r.min) && std::isfinite(r.max) && r.min < r.max);
  const double step = niceStep(r.max - r.min, target_count);
  const double slack = step * 1e-6;
  std::vector<double> ticks;
  for (double k = std::ceil((r.min - slack) / step); k * step <= r.max + slack; k += 1.0) {
    const double v = k * step;
    ticks.push_back(v == 0.0 ? 0.0 : v);  // no -0
  }
  return ticks;
}

AxisRange niceRange(AxisRange r, int target_count) {
  OMNITOPO_EXPECTS("", std::isfinite(r.min) && std::isfinite(r.max) && r.min <= r.max);
  if (r.min == r.max) {
    const double half = r.min == 0.0 ? 1.0 : std::abs(r.min) * 0.1;
    r = {r.min - half, r.max + half};
  }
  const double step = niceStep(r.max - r.min, target_count);
  const double slack = step * 1e-6;
  return {std::floor((r.min + slack) / step) * step, std::ceil((r.max - slack) / step) * step};
}

std::string formatTick(double value, double step) {
  OMNITOPO_EXPECTS("", std::isfinite(value) && std::isfinite(step) && step > 0.0);
  if (std::abs(value) < step * 1e-6) value = 0.0;
  char buf[64];
  if (std::abs(value) >= 1e7 || (value != 0.0 && std::abs(value) < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
    return buf;
  }
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace omnitopo::report
