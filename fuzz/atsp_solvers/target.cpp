// Fuzz: every ATSP solver on arbitrary matrices. Byte 0: n (1..11), byte 1: mode and start, then n*n arcs
// of 2 bytes each (0xFFFF = unreachable; high values scaled up to exercise large costs). Every answer must
// pass checkSolution (the solvers check it themselves), and exact answers must agree.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "omnitopo/solvers/atsp/solve.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnitopo::atsp;
  if (size < 2) return 0;
  const std::size_t n = 1 + data[0] % 11;
  const bool open = data[1] & 0x80;
  const std::size_t start = (data[1] & 0x7F) % n;
  std::vector<Cost> v(n * n, 0);
  std::size_t k = 2;
  for (Cost& c : v) {
    std::uint16_t raw = 0;
    if (k + 1 < size) raw = static_cast<std::uint16_t>(data[k] | data[k + 1] << 8);
    k += 2;
    c = raw == 0xFFFF ? kUnreachable : raw >= 0xF000 ? kMaxArcCost - (raw & 0xFFF) : raw % 64;
  }
  const auto m = CostMatrix::fromRowMajor(n, std::move(v));
  if (!m) std::abort();  // every generated matrix is valid
  const Mode mode = open ? Mode::openFrom(start) : Mode::closed(start);
  Options o;
  o.seed = size;
  o.node_limit = 5000;
  Cost exact = -1;
  for (const auto& solver : allSolvers()) {
    const auto r = solver.solve(m.value(), mode, o);
    if (!r) std::abort();
    checkSolution(m.value(), mode, r.value());
    if (r.value().proven_optimal) {
      if (exact >= 0 && exact != r.value().cost) std::abort();
      exact = r.value().cost;
    }
  }
  return 0;
}
