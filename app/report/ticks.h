#pragma once
// Axis ticks on 1-2-5 steps, as in hand-made paper figures.

#include <string>
#include <vector>

namespace omnitopo::report {

/// A closed interval of an axis, in the axis' unit; min < max when used as a plot range.
struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

/// The smallest 1-2-5 step (1, 2 or 5 times a power of ten) >= span / target_count; span > 0, target_count >= 1.
double niceStep(double span, int target_count);

/// Multiples of niceStep(r.max - r.min, target_count) inside r (ends included up to rounding); r finite, min < max.
std::vector<double> niceTicks(AxisRange r, int target_count);

/// r widened outwards to multiples of its nice step; an empty interval (min == max) is widened around min.
AxisRange niceRange(AxisRange r, int target_count);

/// A tick label with as many decimals as step needs ("0.5", "20", "-1.25"); never "-0".
std::string formatTick(double value, double step);

}  // namespace omnitopo::report
