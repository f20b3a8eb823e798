#pragma once
// Colours of the figures: one palette shared by line charts and maps, so a method keeps its colour.

#include <cstddef>

namespace omnitopo::report {

/// An opaque colour, each channel in 0..1.
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

/// The i-th colour of the series palette (Tableau 10; wraps after 10): 0 blue, 1 orange, 2 green, 3 red, ...
Rgb paletteColour(std::size_t i);

}  // namespace omnitopo::report
