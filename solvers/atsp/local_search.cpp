#include "omnitopo/solvers/atsp/local_search.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "omnitopo/solvers/atsp/assignment.h"
#include "omnitopo/solvers/atsp/held_karp.h"
#include "omnitopo/solvers/atsp/initial_tour.h"
#include "omnitopo/solvers/atsp/rng.h"
#include "omnitopo/solvers/atsp/work_matrix.h"

namespace omnitopo::atsp {

namespace {

using detail::Rng;

// Tuned on TSPLIB (work to reach the optimum over 30-40 seeds): the cheapest arcs beat arcs ranked by
// assignment reduced cost (kro124p 1.5x, ftv64 4x less work); 5 or 7 candidates cost more than they gained.
constexpr int kCandidates = 6;   // cheapest successors and predecessors per node
constexpr int kKickWindow = 30;  // longest segment a kick moves (50: 1.4x more work on kro124p)

/// How far the LK chain looks: at most `steps` steps (2k + 1-opt moves), trying the breadth[d] open steps of
/// largest gain one step deeper at depth d.
struct Neighbourhood {
  int steps;
  int breadth[2];  // at depth 0, and at every later depth
};
// The walks alternate two neighbourhoods. Shallow, sequential 5-opt with breadth 3, is the fast one on
// TSPLIB (4-10x less work on ft53 than depth 3 with breadth 1). Deep, 13-opt chains of breadth 1, is what
// random uniform costs need, whose local optima lie far apart (15-40 arcs from the optimum at n = 100-150):
// generated uniform n = 50-100, 6 seeds each, 5000-kick cap: shallow alone missed the optimum in 8 of 30
// runs, alternating in 2; TSPLIB tuning set (seeds 1-40, work to reach the optimum) about the same as
// shallow alone, where deep alone took 1.8x longer (ft53 3.4x).
constexpr Neighbourhood kShallow{2, {3, 0}};
constexpr Neighbourhood kDeep{6, {1, 1}};
constexpr int kMaxBreadth = 3;
// Up to this n the bound is Held-Karp's optimum (2^9 * 9 * 8 B = 36 KiB of table, microseconds).
constexpr std::size_t kExactBoundMaxN = 10;

/// A Hamiltonian path held as forward runs of the current tour (never reversed): run r covers tour
/// positions lo, lo+1, ..., lo+len-1 (cyclic) and starts at path index first[r].
struct Path {
  static constexpr int kMaxRuns = 2 * kDeep.steps + 1;
  int lo[kMaxRuns];
  int len[kMaxRuns];
  int first[kMaxRuns];
  int runs = 0;
  void append(int l, int count) {
    first[runs] = runs == 0 ? 0 : first[runs - 1] + len[runs - 1];
    lo[runs] = l;
    len[runs] = count;
    ++runs;
  }
};

/// Array tour with positions. Moves: the reversal-free LK chain (extend) and 2-opt with reversal, whose
/// reversed arcs are priced by prefix sums in O(1) (it mends near-symmetric instances such as kro124p).
class Search {
 public:
  explicit Search(const detail::WorkMatrix& w)
      : w_(w), n_(static_cast<int>(w.n)), pos_(w.n), tmp_(w.n), queued_(w.n, 0), fwd_(w.n + 1, 0), bwd_(w.n + 1, 0) {
    buildCandidates();
  }
  /// The search on the transposed matrix `wt` of `forward`'s: its successor candidates are forward's
  /// predecessor candidates and vice versa (what buildCandidates would choose, without sorting again).
  Search(const detail::WorkMatrix& wt, const Search& forward)
      : w_(wt),
        n_(forward.n_),
        k_(forward.k_),
        pos_(wt.n),
        tmp_(wt.n),
        out_(forward.in_),
        in_(forward.out_),
        queued_(wt.n, 0),
        fwd_(wt.n + 1, 0),
        bwd_(wt.n + 1, 0) {}

  /// Makes `tour` the current tour; `cost` is its work cost.
  void setTour(const std::vector<int>& tour, Cost cost) {
    tour_ = tour;
    sums_valid_ = 0;
    for (int p = 0; p < n_; ++p) pos_[tour_[p]] = p;
    cost_ = cost;
#ifdef OMNITOPO_CHECKED
    checkInvariants();
#endif
  }
  /// Work cost of a cycle.
  Cost cycleCost(const std::vector<int>& tour) const {
    Cost sum = 0;
    for (int p = 0; p < n_; ++p) sum += arc(tour[p], tour[p + 1 == n_ ? 0 : p + 1]);
    return sum;
  }
  const std::vector<int>& tour() const { return tour_; }
  Cost cost() const { return cost_; }

  /// ATSP-8: the tour is a permutation with consistent positions and the tracked cost is its cost, so
  /// every move's claimed gain was its real one. O(n); run after every move in checked builds.
  void checkInvariants() const {
    Cost sum = 0;
    for (int q = 0; q < n_; ++q) {
      OMNITOPO_INVARIANT("ATSP-8", tour_[q] >= 0 && tour_[q] < n_ && pos_[tour_[q]] == q);
      sum += arc(tour_[q], tour_[q + 1 == n_ ? 0 : q + 1]);
    }
    OMNITOPO_INVARIANT("ATSP-8", sum == cost_);
  }

  /// The candidate arcs out of every node (the starting tours are built from them).
  std::vector<detail::Arc> candidateArcs() const {
    std::vector<detail::Arc> arcs;
    arcs.reserve(out_.size());
    for (int i = 0; i < n_; ++i)
      for (int r = 0; r < k_; ++r) arcs.push_back({i, out_[static_cast<std::size_t>(i * k_ + r)].node});
    return arcs;
  }

  /// Runs moves until no queued node improves (don't-look bits: only touched nodes are queued).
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
  /// Chooses how far the chain looks (the walks alternate neighbourhoods).
  void setNeighbourhood(const Neighbourhood& nb) { nb_ = nb; }

  /// Random local double bridge A B C D -> A D C B (|B|, |C|, |D| <= a window): the reversal-free 4-opt
  /// move that no sequential move undoes at once (a segment swap A C B is a 3-opt move the chain reverts).
  void kick(Rng& rng) {
    const int window = std::max(1, std::min(kKickWindow, (n_ - 1) / 3));
    const int p = rng.below(n_);
    const int lb = 1 + rng.below(window);
    const int lc = 1 + rng.below(window);
    const int ld = 1 + rng.below(window);
    const int a = tour_[p], b1 = at(p + 1), b2 = at(p + lb), c1 = at(p + lb + 1), c2 = at(p + lb + lc);
    const int d1 = at(p + lb + lc + 1), d2 = at(p + lb + lc + ld), e = at(p + lb + lc + ld + 1);
    cost_ += arc(a, d1) + arc(d2, c1) + arc(c2, b1) + arc(b2, e) - arc(a, b1) - arc(b2, c1) - arc(c2, d1) - arc(d2, e);
    int k = 0;
    for (int q = lb + lc; q < lb + lc + ld; ++q) tmp_[k++] = at(p + 1 + q);
    for (int q = lb; q < lb + lc; ++q) tmp_[k++] = at(p + 1 + q);
    for (int q = 0; q < lb; ++q) tmp_[k++] = at(p + 1 + q);
    for (int i = 0; i < k; ++i) {
      const int q = (p + 1 + i) % n_;
      tour_[q] = tmp_[i];
      pos_[tmp_[i]] = q;
    }
    changed((p + 1) % n_, k);
    for (int x : {a, b1, b2, c1, c2, d1, d2, e}) push(x);
#ifdef OMNITOPO_CHECKED
    checkInvariants();
#endif
  }

 private:
  Cost arc(int i, int j) const { return w_.w[static_cast<std::size_t>(i) * w_.n + static_cast<std::size_t>(j)]; }
  int at(int p) const { return tour_[((p % n_) + n_) % n_]; }
  int succ(int v) const { return tour_[pos_[v] + 1 == n_ ? 0 : pos_[v] + 1]; }
  void push(int v) {
    if (queued_[v]) return;
    queued_[v] = 1;
    queue_.push_back(v);
  }

  void buildCandidates() {
    const int k = std::min(kCandidates, n_ - 1);
    out_.assign(static_cast<std::size_t>(n_) * k, {});
    in_.assign(static_cast<std::size_t>(n_) * k, {});
    k_ = k;
    std::vector<int> others;
    for (int i = 0; i < n_; ++i) {
      others.clear();
      for (int j = 0; j < n_; ++j)
        if (j != i) others.push_back(j);
      std::partial_sort(others.begin(), others.begin() + k, others.end(),
                        [&](int x, int y) { return arc(i, x) != arc(i, y) ? arc(i, x) < arc(i, y) : x < y; });
      for (int r = 0; r < k; ++r) out_[static_cast<std::size_t>(i * k + r)] = {others[r], arc(i, others[r])};
      std::partial_sort(others.begin(), others.begin() + k, others.end(),
                        [&](int x, int y) { return arc(x, i) != arc(y, i) ? arc(x, i) < arc(y, i) : x < y; });
      for (int r = 0; r < k; ++r) in_[static_cast<std::size_t>(i * k + r)] = {others[r], arc(others[r], i)};
    }
  }

  // --- the path s_ ... e as forward runs of the tour: a node's path index from its position, and back ---
  int indexOf(const Path& p, int x) const {
    const int q = pos_[x];
    for (int r = 0; r < p.runs; ++r) {
      int t = q - p.lo[r];
      if (t < 0) t += n_;
      if (t < p.len[r]) return p.first[r] + t;
    }
    OMNITOPO_INVARIANT("ATSP-8", false);  // every node lies on the path
    return -1;
  }
  int nodeAt(const Path& p, int idx) const {
    int r = 0;
    while (idx >= p.first[r] + p.len[r]) ++r;
    const int q = p.lo[r] + idx - p.first[r];
    return tour_[q >= n_ ? q - n_ : q];
  }
  /// Appends path indices [from, to) of p to out.
  void appendRange(Path& out, const Path& p, int from, int to) const {
    for (int r = 0; r < p.runs && from < to; ++r) {
      const int a = std::max(from, p.first[r]);
      const int b = std::min(to, p.first[r] + p.len[r]);
      if (a >= b) continue;
      int l = p.lo[r] + a - p.first[r];
      if (l >= n_) l -= n_;
      out.append(l, b - a);
    }
  }
  /// The path after the step with new arcs e -> b, b- -> d+: P[0, ib) P[id1, n) P[ib, id1) (ends at d).
  Path stepped(const Path& p, int ib, int id1) const {
    Path q;
    appendRange(q, p, 0, ib);
    appendRange(q, p, id1, n_);
    appendRange(q, p, ib, id1);
    return q;
  }

  struct Step {
    Cost gain;  // removed minus added, the closing arc not yet counted
    int ib, id1, d;
  };

  /// LK chain: the path p = s_ ... e (gain g = removed - added so far, `depth` steps made) is extended by one
  /// step: a new arc e -> b splits it into s_..b- and a cycle b..e; removing d -> d+ on that cycle and adding
  /// b- -> d+ gives the path s_..b- d+..e b..d. Closing with d -> s_ ends the move. Applies the first improving
  /// closed move (first found: greedier choices measured worse), else tries the open steps of largest gain
  /// one step deeper, as many as the neighbourhood's breadth at this depth.
  bool extend(const Path& p, int e, Cost g, int depth) {
    Step keep[kMaxBreadth];
    int kept = 0;
    const int breadth = depth + 1 >= nb_.steps ? 0 : nb_.breadth[depth == 0 ? 0 : 1];
    Cost best_close = 0;
    Step close{};
    const int s = s_;
    auto consider = [&](Cost gb, int ib, int d, int d1, int id1) {
      const Cost gd = gb + arc(d, d1);
      if (gd <= 0) return;
      const Cost gc = gd - arc(d, s);
      if (gc > 0 && best_close == 0) {
        best_close = gc;
        close = {gd, ib, id1, d};
      }
      if (breadth == 0) return;
      int k = kept < breadth ? kept++ : breadth;
      if (k == breadth && gd <= keep[breadth - 1].gain) return;
      if (k == breadth) k = breadth - 1;
      while (k > 0 && keep[k - 1].gain < gd) {
        keep[k] = keep[k - 1];
        --k;
      }
      keep[k] = {gd, ib, id1, d};
    };
    const Candidate* out_e = &out_[static_cast<std::size_t>(e) * k_];
    const Candidate* in_s = &in_[static_cast<std::size_t>(s) * k_];
    // The closing candidates d -> s and their successors do not depend on b: located once, at the first b.
    int id_s[kCandidates], d1_s[kCandidates];
    bool located = false;
    for (int cb = 0; cb < k_ && best_close == 0; ++cb) {
      const int b = out_e[cb].node;
      if (b == s) continue;
      const Cost g1 = g - out_e[cb].cost;
      if (g1 <= 0) break;  // candidates are cheapest first: no later b has a positive gain either
      if (!located) {
        for (int cd = 0; cd < k_; ++cd) {
          const int d = in_s[cd].node;
          id_s[cd] = d == s ? -1 : indexOf(p, d);
          d1_s[cd] = id_s[cd] >= 0 && id_s[cd] < n_ - 1 ? nodeAt(p, id_s[cd] + 1) : -1;
        }
        located = true;
      }
      const int ib = indexOf(p, b);
      const int b0 = nodeAt(p, ib - 1);
      const Cost g2 = g1 + arc(b0, b);
      const Candidate* out_b0 = &out_[static_cast<std::size_t>(b0) * k_];
      for (int cd = 0; cd < k_ && best_close == 0; ++cd) {  // new arc b- -> d+ a candidate of b-
        const int d1 = out_b0[cd].node;
        const int id1 = d1 == s ? 0 : indexOf(p, d1);
        if (id1 <= ib) continue;
        consider(g2 - out_b0[cd].cost, ib, nodeAt(p, id1 - 1), d1, id1);
      }
      for (int cd = 0; cd < k_ && best_close == 0; ++cd) {  // closing arc d -> s a candidate of s
        const int id = id_s[cd];
        if (id < ib || id >= n_ - 1) continue;
        consider(g2 - arc(b0, d1_s[cd]), ib, in_s[cd].node, d1_s[cd], id + 1);
      }
    }
    if (best_close > 0) {
      apply(stepped(p, close.ib, close.id1), best_close);
      return true;
    }
    for (int k = 0; k < kept; ++k)
      if (extend(stepped(p, keep[k].ib, keep[k].id1), keep[k].d, keep[k].gain, depth + 1)) return true;
    return false;
  }

  /// Forward and backward arc sums along the tour, for O(1) reversal gains: entries up to sums_valid_ are
  /// current, the rest are rebuilt when a gain is priced (O(n) at most; moves mostly rewrite a suffix).
  void prefixSums() {
    if (sums_valid_ == n_) return;
    for (int q = sums_valid_; q < n_; ++q) {
      const int x = tour_[q], y = tour_[q + 1 == n_ ? 0 : q + 1];
      fwd_[q + 1] = fwd_[q] + arc(x, y);
      bwd_[q + 1] = bwd_[q] + arc(y, x);
    }
    sums_valid_ = n_;
  }
  /// Tour positions first, first + 1, ..., first + count - 1 (cyclic) were rewritten: the arcs from position
  /// first - 1 on changed, so the sums from entry first on are stale (all of them when the range wraps).
  void changed(int first, int count) {
    const int valid = first == 0 || first + count > n_ ? 0 : first - 1;
    sums_valid_ = std::min(sums_valid_, valid);
  }
  /// Sum over the arcs from position i forward to position j (cyclic), in tour direction or reversed.
  Cost span(const std::vector<Cost>& sums, int i, int j) const {
    return j >= i ? sums[j] - sums[i] : sums[n_] - sums[i] + sums[j];
  }

  /// 2-opt with reversal: a -> a1 ... c -> c1 becomes a -> c ... a1 -> c1 (the inner path reversed, so
  /// its arcs change cost too: gain counts both directions' sums).
  bool twoOpt(int a) {
    const int a1 = succ(a);
    const int pa1 = pos_[a1];
    const Cost removed = arc(a, a1);
    auto gainOf = [&](int c) -> Cost {
      prefixSums();
      const int c1 = succ(c);
      const int pc = pos_[c];
      return removed + arc(c, c1) + span(fwd_, pa1, pc) - arc(a, c) - arc(a1, c1) - span(bwd_, pa1, pc);
    };
    const Candidate* out_a = &out_[static_cast<std::size_t>(a) * k_];
    for (int k = 0; k < k_; ++k) {  // new arc a -> c a candidate
      const int c = out_a[k].node;
      if (removed - out_a[k].cost <= 0) break;  // cheapest first: no later c gains either
      if (c == a1) continue;
      const Cost g = gainOf(c);
      if (g > 0) return reverse(a1, c, g);
    }
    const Candidate* out_a1 = &out_[static_cast<std::size_t>(a1) * k_];
    for (int k = 0; k < k_; ++k) {  // new arc a1 -> c1 a candidate
      const int c1 = out_a1[k].node;
      if (c1 == a) continue;
      const int c = tour_[pos_[c1] == 0 ? n_ - 1 : pos_[c1] - 1];
      if (c == a1) continue;
      const Cost g = gainOf(c);
      if (g > 0) return reverse(a1, c, g);
    }
    return false;
  }
  /// Reverses the tour from x forward to y (cyclic positions).
  bool reverse(int x, int y, Cost gain) {
    int i = pos_[x], j = pos_[y];
    int len = j - i;
    if (len < 0) len += n_;
    changed(i, len + 1);
    for (int k = 0; k < (len + 1) / 2; ++k) {
      std::swap(tour_[i], tour_[j]);
      pos_[tour_[i]] = i;
      pos_[tour_[j]] = j;
      i = i + 1 == n_ ? 0 : i + 1;
      j = j == 0 ? n_ - 1 : j - 1;
    }
    const int before = tour_[pos_[y] == 0 ? n_ - 1 : pos_[y] - 1];
    const int after = succ(x);
    for (int v : {before, y, x, after}) push(v);
    cost_ -= gain;
#ifdef OMNITOPO_CHECKED
    checkInvariants();
#endif
    return true;
  }

  /// One improving move that removes the arc a -> succ(a): the reversal-free chain first, then 2-opt.
  bool improveFrom(int a) {
    s_ = succ(a);
    Path p;
    p.append(pos_[s_], n_);
    if (extend(p, a, arc(a, s_), 0)) return true;
    return twoOpt(a);
  }

  /// Makes the closed path the tour; the ends of its runs are the nodes whose arcs changed. The longest run
  /// stays in place and the others follow it (n minus its length writes, not n).
  void apply(const Path& p, Cost gain) {
    int keep = 0;
    for (int r = 1; r < p.runs; ++r)
      if (p.len[r] > p.len[keep]) keep = r;
    int k = 0;
    for (int i = 1; i < p.runs; ++i) {
      const int r = (keep + i) % p.runs;
      push(tour_[p.lo[r]]);
      for (int j = 0, q = p.lo[r]; j < p.len[r]; ++j, q = q + 1 == n_ ? 0 : q + 1) tmp_[k++] = tour_[q];
      push(tmp_[k - 1]);
    }
    int q = p.lo[keep] + p.len[keep];
    push(tour_[p.lo[keep]]);
    push(tour_[(q - 1) % n_]);
    changed(q % n_, k);
    for (int i = 0; i < k; ++i, ++q) {
      if (q >= n_) q -= n_;
      tour_[q] = tmp_[i];
      pos_[tmp_[i]] = q;
    }
    cost_ -= gain;
#ifdef OMNITOPO_CHECKED
    checkInvariants();
#endif
  }

  const detail::WorkMatrix& w_;
  Neighbourhood nb_ = kShallow;
  int n_;
  int k_ = 0;
  int s_ = 0;  // start of the path the current chain works on
  std::vector<int> tour_, pos_, tmp_;
  struct Candidate {
    int node;
    Cost cost;  // of the arc to (out_) or from (in_) node: read next to the id, not from the matrix
  };
  std::vector<Candidate> out_, in_;  // n * k_ candidate successors / predecessors, cheapest first
  std::vector<int> queue_;
  std::size_t head_ = 0;
  std::vector<char> queued_;
  Cost cost_ = 0;
  std::vector<Cost> fwd_, bwd_;  // n + 1 prefix sums of the tour's arcs forward / reversed (entry 0 is 0)
  int sums_valid_ = 0;
};

}  // namespace

Guarantees localSearchGuarantees() { return {.exact = false, .anytime = true}; }

std::size_t exactBoundMaxN() { return kExactBoundMaxN; }

// Up to 12 nodes: 8n kicks (random costs, 200 instances per n in 5..12: 4n missed the optimum on 6, by up
// to 12%); up to exactBoundMaxN() the search stops as soon as it meets Held-Karp's optimum. Above, 50n is
// only a cap: the stall rule ends the search first.
std::uint64_t defaultKicks(std::size_t n) {
  const auto k = static_cast<std::uint64_t>(n);
  return n <= 12 ? 8 * k : 50 * k;
}

// TSPLIB tuning set (seeds 1-40, kicks to reach the optimum with restarts every restartKicks): the slowest
// runs needed 450 (ft53) and 800 (p43) kicks; a kick changes O(1) arcs, so larger tours need more.
std::uint64_t stallKicks(std::size_t n) { return std::max<std::uint64_t>(360, 3 * static_cast<std::uint64_t>(n)); }

namespace detail {

namespace {

// A walk restarts after this many kicks without a better tour, kicking one double bridge more every third
// of that: 60 kicks, as tuned on TSPLIB (twice that took 1.3x the work to reach the optima, no restarts 2.3x).
std::uint64_t restartKicks(std::size_t n) { return std::max<std::uint64_t>(60, static_cast<std::uint64_t>(n) / 2); }

// Starting tours: greedy over the candidate arcs, arc order perturbed by up to 5% per seed and restart.
constexpr int kStartNoisePermille = 50;
constexpr std::uint64_t kStartSalt = 0x2545F4914F6CDD1DULL;  // the starts' generator is not the kicks'

}  // namespace

// The walk: from a greedy start, kick and re-optimise, keep the result when it costs no more than the walk's
// tour (equal tours let it drift across plateaus). While the walk finds nothing better, each kick applies one
// more double bridge (every stall/6 kicks); after stall/2 kicks it restarts from a new greedy tour, every
// other walk on the transposed matrix (its chain extends the other end of the path: the mirrored moves,
// which the forward chain lacks). With its own budget the search ends once the best tour is stall kicks old
// and the current walk has stalled too (a restarted walk still descending is not cut short).
// Measured on TSPLIB (seeds 1-500 on ft53, 1-300 on the others) against the previous walk (nearest-neighbour
// start, tours within one average arc of the best kept, 300-500 kicks): runs above 1% of the optimum
// ft53 9/500 -> 0, kro124p 1.94% worst -> 0.03% (3 misses of 300), instructions per run (mean, seeds 1-20)
// kro124p 69 -> 40 Mi, ft53 41 -> 44 Mi. The greedy start gave most of kro124p's gain (its local optimum is
// 3.4% above the optimum, nearest neighbour's 9.7%), the alternating direction most of ft53's (on the
// transposed ft53 alone 1 run of 500 ended above 1%, on the forward one 9; on kro124p 1 of 300 missed).
std::vector<std::size_t> iteratedLocalSearch(const WorkMatrix& w, const Options& options, double t0, Cost lower_bound,
                                             Cost* cost, std::uint64_t* kicks, StopReason* stop) {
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
  WorkMatrix wt = w;  // the transposed matrix: its tours are the reversed tours, at the same cost
  for (std::size_t i = 0; i < w.n; ++i)
    for (std::size_t j = 0; j < w.n; ++j) wt.w[j * w.n + i] = w(i, j);
  Search forward(w);
  Search backward(wt, forward);
  forward.setNeighbourhood(kShallow);
  backward.setNeighbourhood(kDeep);
  const std::vector<Arc> arcs = forward.candidateArcs();
  Rng kick_rng(options.seed ^ 0x5DEECE66DULL);
  Rng start_rng(options.seed ^ kStartSalt);
  bool transposed = false;  // which search the walk runs in; tours of `backward` are reversed
  auto search = [&]() -> Search& { return transposed ? backward : forward; };
  auto reversedIf = [](bool flip, std::vector<int> t) {
    if (flip) std::reverse(t.begin(), t.end());
    return t;
  };
  auto startWalk = [&] {
    const std::vector<int> t = reversedIf(transposed, greedyCycle(w, arcs, start_rng, kStartNoisePermille));
    search().setTour(t, search().cycleCost(t));
    search().pushAll();
    search().optimise();
  };
  startWalk();
  std::vector<int> walk = search().tour();
  Cost walk_cost = search().cost();
  std::vector<int> best = walk;
  Cost best_cost = walk_cost;
  const bool own_budget = options.max_kicks == 0;
  // With a time budget the search restarts until it is spent: only the clock, the bound or the target stop it.
  const bool timed = own_budget && hasTimeBudget(options);
  const std::uint64_t limit = timed        ? std::numeric_limits<std::uint64_t>::max()
                              : own_budget ? defaultKicks(w.n)
                                           : options.max_kicks;
  const Cost target = std::max(lower_bound, options.target_cost);
  const std::uint64_t stall = stallKicks(w.n);
  const std::uint64_t restart_after = restartKicks(w.n), escalate_every = restart_after / 3;
  std::uint64_t walk_improved = 0, best_improved = 0;  // kick counts at the last improvement
  auto keepIfBest = [&] {
    if (walk_cost >= best_cost) return;
    best = reversedIf(transposed, walk);
    best_cost = walk_cost;
    best_improved = *kicks;
  };
  while (best_cost > target) {
    const bool walk_stalled = *kicks - walk_improved >= restart_after;
    if (*kicks >= limit || (own_budget && !timed && walk_stalled && *kicks - best_improved >= stall)) {
      *stop = StopReason::KickLimit;
      break;
    }
    if (outOfTime(options, t0)) {
      *stop = StopReason::TimeLimit;
      break;
    }
    if (walk_stalled) {
      transposed = !transposed;
      startWalk();
      walk = search().tour();
      walk_cost = search().cost();
      walk_improved = *kicks;
      keepIfBest();
      continue;
    }
    ++*kicks;
    const std::uint64_t bridges = 1 + (*kicks - walk_improved) / escalate_every;
    for (std::uint64_t b = 0; b < bridges; ++b) search().kick(kick_rng);
    search().optimise();
    if (search().cost() > walk_cost) {
      search().setTour(walk, walk_cost);
      continue;
    }
    if (search().cost() < walk_cost) walk_improved = *kicks;
    walk = search().tour();
    walk_cost = search().cost();
    keepIfBest();
  }
  OMNITOPO_ENSURES("ATSP-9", *kicks <= limit);
  OMNITOPO_ENSURES("ATSP-9", !timed || *stop != StopReason::KickLimit);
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
  // Up to kExactBoundMaxN Held-Karp's optimum is the bound: the search stops (proven) as soon as it meets it,
  // where the assignment bound, rarely tight, would let it spend its whole budget on an optimal tour. A memory
  // limit too small for even that table leaves the assignment bound.
  const auto hk = w.n <= kExactBoundMaxN ? solveHeldKarp(c, mode, options) : Result<Solution>(Error{"", ""});
  if (hk.ok())
    lb = w.cycleCost(hk.value().order);
  else if (w.n > 1 && detail::solveAssignment(w, forbidden, ap))
    lb = ap.value;
  Cost cost = 0;
  std::uint64_t kicks = 0;
  StopReason stop = StopReason::Completed;
  std::vector<std::size_t> cycle = detail::iteratedLocalSearch(w, options, t0, lb, &cost, &kicks, &stop);
  Solution s = detail::finishSolution(c, mode, w, std::move(cycle), w.n <= 3 ? cost : lb);
  s.solver = "local-search";
  s.guarantees = localSearchGuarantees();
  s.nodes = kicks;
  s.stop = s.proven_optimal ? StopReason::Completed : stop;
  s.time_s = detail::elapsed(options, t0);
  return s;
}

}  // namespace omnitopo::atsp
