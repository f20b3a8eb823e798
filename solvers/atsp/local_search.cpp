#include "solvers/atsp/local_search.h"

#include <algorithm>
#include <numeric>

#include "solvers/atsp/assignment.h"
#include "solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {

namespace {

/// splitmix64: a fixed, portable generator (std distributions differ between standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, bound), bound >= 1 (the modulo bias is irrelevant here).
  int below(int bound) { return static_cast<int>(next() % static_cast<std::uint64_t>(bound)); }

 private:
  std::uint64_t s_;
};

constexpr int kCandidates = 8;  // candidate successors and predecessors per node
constexpr int kKickWindow = 50; // longest segment a kick moves

/// Array tour with positions; all moves keep orientation (no reversal).
class Search {
 public:
  Search(const detail::WorkMatrix& w, const std::vector<Cost>& u, const std::vector<Cost>& v)
      : w_(w), n_(static_cast<int>(w.n)), pos_(w.n), tmp_(w.n), queued_(w.n, 0) {
    buildCandidates(u, v);
  }

  void setTour(std::vector<int> tour) {
    tour_ = std::move(tour);
    for (int p = 0; p < n_; ++p) pos_[tour_[p]] = p;
    cost_ = 0;
    for (int p = 0; p < n_; ++p) cost_ += arc(tour_[p], tour_[(p + 1) % n_]);
  }
  const std::vector<int>& tour() const { return tour_; }
  Cost cost() const { return cost_; }

  /// Nearest-neighbour tour from `start` over the work costs.
  std::vector<int> nearestNeighbour(int start) const {
    std::vector<int> t{start};
    std::vector<char> used(n_, 0);
    used[start] = 1;
    for (int k = 1; k < n_; ++k) {
      const int from = t.back();
      int best = -1;
      for (int j = 0; j < n_; ++j)
        if (!used[j] && (best < 0 || arc(from, j) < arc(from, best))) best = j;
      used[best] = 1;
      t.push_back(best);
    }
    return t;
  }

  /// Runs moves until no queued node improves.
  void optimise() {
    while (head_ != queue_.size()) {
      const int a = queue_[head_++];
      if (head_ == queue_.size()) {
        queue_.clear();
        head_ = 0;
      }
      queued_[a] = 0;
      if (improveFrom(a)) push(a);
    }
  }
  void pushAll() {
    for (int v : tour_) push(v);
  }

  /// Random segment swap A B C -> A C B with |B|, |C| <= a window (a local double-bridge).
  void kick(Rng& rng) {
    const int window = std::max(1, std::min(kKickWindow, (n_ - 1) / 3));
    const int p = rng.below(n_);
    const int lb = 1 + rng.below(window);
    const int lc = 1 + rng.below(window);
    const int a = tour_[p];
    const int b1 = at(p + 1), b2 = at(p + lb), c1 = at(p + lb + 1), c2 = at(p + lb + lc), d = at(p + lb + lc + 1);
    cost_ += arc(a, c1) + arc(c2, b1) + arc(b2, d) - arc(a, b1) - arc(b2, c1) - arc(c2, d);
    swapAdjacent(p + 1, lb, lc);
    for (int x : {a, b1, b2, c1, c2, d}) push(x);
  }

 private:
  Cost arc(int i, int j) const { return w_.w[static_cast<std::size_t>(i) * w_.n + static_cast<std::size_t>(j)]; }
  int at(int p) const { return tour_[((p % n_) + n_) % n_]; }
  int succ(int v) const { return tour_[pos_[v] + 1 == n_ ? 0 : pos_[v] + 1]; }
  int pred(int v) const { return tour_[pos_[v] == 0 ? n_ - 1 : pos_[v] - 1]; }
  int off(int from, int x) const {
    const int d = pos_[x] - pos_[from];
    return d < 0 ? d + n_ : d;
  }
  void push(int v) {
    if (queued_[v]) return;
    queued_[v] = 1;
    queue_.push_back(v);
  }

  void buildCandidates(const std::vector<Cost>& u, const std::vector<Cost>& v) {
    const int k = std::min(kCandidates, n_ - 1);
    auto rc = [&](int i, int j) { return arc(i, j) - (u.empty() ? 0 : u[i] + v[j]); };
    out_.assign(static_cast<std::size_t>(n_) * k, 0);
    in_.assign(static_cast<std::size_t>(n_) * k, 0);
    k_ = k;
    std::vector<int> others;
    for (int i = 0; i < n_; ++i) {
      others.clear();
      for (int j = 0; j < n_; ++j)
        if (j != i) others.push_back(j);
      std::partial_sort(others.begin(), others.begin() + k, others.end(), [&](int x, int y) {
        return rc(i, x) != rc(i, y) ? rc(i, x) < rc(i, y) : x < y;
      });
      std::copy_n(others.begin(), k, out_.begin() + static_cast<std::ptrdiff_t>(i) * k);
      std::partial_sort(others.begin(), others.begin() + k, others.end(), [&](int x, int y) {
        return rc(x, i) != rc(y, i) ? rc(x, i) < rc(y, i) : x < y;
      });
      std::copy_n(others.begin(), k, in_.begin() + static_cast<std::ptrdiff_t>(i) * k);
    }
  }

  /// One improving segment insertion with new arcs a -> b and d -> succ(a), if any (first found).
  bool improveFrom(int a) {
    const int a1 = succ(a);
    const Cost wa = arc(a, a1);
    for (int ib = 0; ib < k_; ++ib) {
      const int b = out_[static_cast<std::size_t>(a) * k_ + ib];
      if (b == a1) continue;
      const Cost g1 = wa - arc(a, b);
      if (g1 <= 0) continue;
      const int b0 = pred(b);
      const int ob = off(a, b);
      const Cost wb = arc(b0, b);
      for (int id = 0; id < k_; ++id) {
        const int d = in_[static_cast<std::size_t>(a1) * k_ + id];
        if (d == a || off(a, d) < ob) continue;  // d must end the segment that starts at b
        const int d1 = succ(d);
        const Cost gain = g1 + wb + arc(d, d1) - arc(d, a1) - arc(b0, d1);
        if (gain <= 0) continue;
        applyMove(a, a1, b0, b, d, d1, gain);
        return true;
      }
      // The same move reached through its third new arc b- -> d+ (d+ a candidate successor of b-).
      for (int id = 0; id < k_; ++id) {
        const int d1 = out_[static_cast<std::size_t>(b0) * k_ + id];
        const int od1 = off(a, d1);
        if (d1 != a && od1 <= ob) continue;  // d = pred(d+) must lie in b .. pred(a)
        const int d = pred(d1);
        const Cost gain = g1 + wb + arc(d, d1) - arc(d, a1) - arc(b0, d1);
        if (gain <= 0) continue;
        applyMove(a, a1, b0, b, d, d1, gain);
        return true;
      }
    }
    return false;
  }

  /// B = a1..b0, C = b..d, X = d1..a  ->  X C B (new arcs a -> b, d -> a1, b0 -> d1).
  void applyMove(int a, int a1, int b0, int b, int d, int d1, Cost gain) {
    const int len_b = off(a, b0);
    const int len_c = off(a, d) - off(a, b) + 1;
    const int len_x = n_ - len_b - len_c;
    if (len_b + len_c <= len_c + len_x && len_b + len_c <= len_x + len_b)
      swapAdjacent(pos_[a1], len_b, len_c);
    else if (len_c + len_x <= len_x + len_b)
      swapAdjacent(pos_[b], len_c, len_x);
    else
      swapAdjacent(pos_[d1], len_x, len_b);
    cost_ -= gain;
    for (int x : {a1, b0, b, d, d1}) push(x);
  }

  /// Cyclic positions [p, p+lp) and [p+lp, p+lp+lq) swap places.
  void swapAdjacent(int p, int lp, int lq) {
    const int len = lp + lq;
    for (int k = 0; k < len; ++k) tmp_[k] = tour_[(p + (k + lp) % len) % n_];
    for (int k = 0; k < len; ++k) {
      const int q = (p + k) % n_;
      tour_[q] = tmp_[k];
      pos_[tmp_[k]] = q;
    }
  }

  const detail::WorkMatrix& w_;
  int n_;
  int k_ = 0;
  std::vector<int> tour_, pos_, tmp_;
  std::vector<int> out_, in_;  // n * k_ candidate successors / predecessors, best first
  std::vector<int> queue_;
  std::size_t head_ = 0;
  std::vector<char> queued_;
  Cost cost_ = 0;
};

}  // namespace

Guarantees localSearchGuarantees() { return {.exact = false, .anytime = true}; }

std::uint64_t defaultKicks(std::size_t n) { return n <= 12 ? 4 * static_cast<std::uint64_t>(n) : 3000; }

namespace detail {

std::vector<std::size_t> iteratedLocalSearch(const WorkMatrix& w, const Options& options, double t0,
                                             const std::vector<Cost>& u, const std::vector<Cost>& v,
                                             Cost lower_bound, Cost* cost, std::uint64_t* kicks,
                                             StopReason* stop) {
  const int n = static_cast<int>(w.n);
  *kicks = 0;
  *stop = StopReason::Completed;
  if (n <= 3) {  // one or two cycles: compare them
    std::vector<std::size_t> best(w.n);
    std::iota(best.begin(), best.end(), std::size_t{0});
    std::vector<std::size_t> other = best;
    if (n == 3) std::swap(other[1], other[2]);
    if (w.cycleCost(other) < w.cycleCost(best)) best = other;
    *cost = w.cycleCost(best);
    return best;
  }
  Search search(w, u, v);
  search.setTour(search.nearestNeighbour(static_cast<int>(w.start)));
  search.pushAll();
  search.optimise();
  std::vector<int> saved = search.tour();
  Cost saved_cost = search.cost();
  std::vector<int> best = saved;
  Cost best_cost = saved_cost;
  const std::uint64_t limit = options.max_kicks > 0 ? options.max_kicks : defaultKicks(w.n);
  // After 2n kicks without improvement the run restarts from a nearest-neighbour tour of a random node
  // (measured on TSPLIB: restarts, not more kicks, are what escapes the deep basins of ftv33 and ftv38).
  const std::uint64_t stall_limit = 2 * static_cast<std::uint64_t>(w.n);
  std::uint64_t stall = 0;
  Rng rng(options.seed ^ 0x5DEECE66DULL);
  while (best_cost > lower_bound) {
    if (*kicks >= limit) {
      *stop = StopReason::KickLimit;
      break;
    }
    if ((*kicks & 7U) == 0 && outOfTime(options, t0)) {
      *stop = StopReason::TimeLimit;
      break;
    }
    ++*kicks;
    if (++stall > stall_limit) {
      stall = 0;
      search.setTour(search.nearestNeighbour(rng.below(n)));
      search.pushAll();
    } else {
      search.kick(rng);
    }
    search.optimise();
    if (search.cost() <= saved_cost || stall == 0) {  // accept equal: walks plateaus
      if (search.cost() < saved_cost) stall = 0;
      saved = search.tour();
      saved_cost = search.cost();
      if (saved_cost < best_cost) {
        best = saved;
        best_cost = saved_cost;
      }
    } else {
      search.setTour(saved);
    }
  }
  *cost = best_cost;
  return {best.begin(), best.end()};
}

}  // namespace detail

Result<Solution> solveLocalSearch(const CostMatrix& c, const Mode& mode, const Options& options) {
  if (auto s = validateMode(c, mode); !s) return s.error();
  if (auto s = options.validate(); !s) return s.error();
  const double t0 = detail::clockNow(options);
  const detail::WorkMatrix w = detail::makeWorkMatrix(c, mode);
  std::vector<std::uint8_t> forbidden(w.n * w.n, 0);
  for (std::size_t i = 0; i < w.n; ++i) forbidden[i * w.n + i] = 1;
  detail::Assignment ap;
  Cost lb = 0;
  if (w.n > 1 && detail::solveAssignment(w, forbidden, ap)) lb = ap.value;
  Cost cost = 0;
  std::uint64_t kicks = 0;
  StopReason stop = StopReason::Completed;
  std::vector<std::size_t> cycle = detail::iteratedLocalSearch(w, options, t0, ap.u, ap.v, lb, &cost, &kicks, &stop);
  Solution s = detail::finishSolution(c, mode, w, std::move(cycle), w.n <= 3 ? cost : lb);
  s.solver = "local-search";
  s.guarantees = localSearchGuarantees();
  s.nodes = kicks;
  s.stop = s.proven_optimal ? StopReason::Completed : stop;
  s.time_s = detail::elapsed(options, t0);
  return s;
}

}  // namespace omnitopo::atsp
