#pragma once
// Line charts for run reports and benchmarks: coverage in % or explored volume in m³ over sim time, one curve per
// method, drawn as a paper figure (1-2-5 ticks, light grid, legend) into a PNG with cairo.

#include <optional>
#include <string>
#include <vector>

#include "omnitopo/app/report/colour.h"
#include "omnitopo/app/report/ticks.h"
#include "omnitopo/core/result.h"

namespace omnitopo::report {

/// One named curve: samples (x[i], y[i]) joined in order; x and y the same non-zero length, all finite.
struct Series {
  std::string name;           ///< legend entry, for example "topo"; not empty
  std::vector<double> x;      ///< abscissae, in the plot's x unit
  std::vector<double> y;      ///< ordinates, in the plot's y unit
  std::optional<Rgb> colour;  ///< default: paletteColour(index of the series)
  bool dashed = false;        ///< dashed instead of solid, for a reference curve
};

/// Where the legend goes inside the plot frame; Auto picks the corner the curves cross least.
enum class LegendPlace { Auto, TopLeft, TopRight, BottomLeft, BottomRight, Hidden };

/// A line chart: labels carry their units, for example "sim time [s]" and "coverage [%]".
struct LinePlot {
  std::string title;                 ///< above the frame; may be empty
  std::string x_label;               ///< below the x axis, with unit
  std::string y_label;               ///< left of the y axis (rotated), with unit
  std::vector<Series> series;        ///< at least one
  std::optional<AxisRange> x_range;  ///< default: the data's range widened to nice ticks
  std::optional<AxisRange> y_range;  ///< e.g. {0, 100} for coverage in %; samples outside are clipped by the frame
  bool y_from_zero = true;           ///< without y_range, the automatic y range includes 0 (volumes, coverage)
  LegendPlace legend = LegendPlace::Auto;
  int width_px = 900;   ///< image width, 200..10000
  int height_px = 600;  ///< image height, 200..10000
};

/// Checks a plot's inputs: an Error names the field, for example "series[1] 'dense'.y[7]: is NaN".
Status validate(const LinePlot& plot);

/// Draws plot into a PNG of width_px x height_px at png_path; an Error for invalid input or an unwritable path.
Status plotSeries(const LinePlot& plot, const std::string& png_path);

/// Draws the panels left to right into one PNG (width: sum of widths, height: the largest), for example coverage
/// and explored volume of two methods side by side; at least one panel, each valid.
Status plotPanels(const std::vector<LinePlot>& panels, const std::string& png_path);

}  // namespace omnitopo::report
