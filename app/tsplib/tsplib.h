#pragma once
// TSPLIB reader for explicit-weight TSP/ATSP instances (Reinelt 1991): FULL_MATRIX and the triangular
// formats (UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW and their _COL forms, which are symmetric).
// Errors name the source, the line and the field.

#include <cstddef>
#include <string>
#include <string_view>

#include "omnitopo/core/result.h"
#include "omnitopo/solvers/atsp/cost_matrix.h"

namespace omnitopo::tsplib {

/// A parsed instance. Invariant (TSP-1): matrix.size() == dimension.
struct Instance {
  std::string name;         ///< NAME, or "" if absent
  std::string type;         ///< TYPE: "ATSP" or "TSP"
  std::string comment;      ///< COMMENT lines joined by "; "
  std::size_t dimension;    ///< DIMENSION
  std::string format;       ///< EDGE_WEIGHT_FORMAT
  atsp::CostMatrix matrix;  ///< diagonal ignored (TSPLIB stores a sentinel there)
};

/// Parses TSPLIB text; `source` names it in errors ("br17.atsp:7: EDGE_WEIGHT_SECTION: ...").
Result<Instance> parse(std::string_view text, std::string_view source = "<string>");

/// Reads and parses a file; an unreadable file is an Error naming the path.
Result<Instance> load(const std::string& path);

}  // namespace omnitopo::tsplib
