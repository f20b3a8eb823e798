#include "omnitopo/app/cli/atsp_command.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "omnitopo/app/tsplib/tsplib.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::cli {

namespace {

struct AtspArgs {
  std::string file;
  std::string solver = "auto";
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::uint64_t seed = 1;
  std::uint64_t node_limit = atsp::Options{}.node_limit;
};

void runAtsp(const AtspArgs& args) {
  const auto inst = tsplib::load(args.file);
  if (!inst) throw std::runtime_error(inst.error().describe());
  atsp::Options options;
  options.seed = args.seed;
  options.time_limit_s = args.time_limit_s;
  options.node_limit = args.node_limit;
  // The application owns the clock: monotonic seconds, handed to the pure solver.
  options.now_s = harness::steadySeconds;
  const auto mode = atsp::Mode::closed(0);
  const auto& m = inst.value().matrix;
  Result<atsp::Solution> r = Error{"no solver", "--solver"};
  if (args.solver == "exact")
    r = atsp::solveExact(m, mode, options);
  else if (args.solver == "heuristic")
    r = atsp::solveLocalSearch(m, mode, options);
  else
    r = atsp::solve(m, mode, options);
  if (!r) throw std::runtime_error(args.file + ": " + r.error().describe());
  const atsp::Solution& s = r.value();
  nlohmann::json out;
  out["name"] = inst.value().name;
  out["n"] = m.size();
  out["length"] = s.cost == atsp::kUnreachable ? nlohmann::json(nullptr) : nlohmann::json(s.cost);
  out["proven_optimal"] = s.proven_optimal;
  out["lower_bound"] = s.lower_bound == atsp::kUnreachable ? nlohmann::json(nullptr) : nlohmann::json(s.lower_bound);
  out["time_ms"] = s.time_s * 1e3;
  out["solver"] = s.solver;
  std::printf("%s\n", out.dump().c_str());
}

}  // namespace

void registerAtspCommand(CLI::App& app) {
  auto args = std::make_shared<AtspArgs>();
  CLI::App* cmd = app.add_subcommand("atsp", "Solve a TSPLIB ATSP file (closed tour); print one JSON object");
  cmd->add_option("file", args->file, "TSPLIB file (EXPLICIT weights)")->required();
  cmd->add_option("--solver", args->solver, "exact, heuristic or auto")
      ->check(CLI::IsMember({"exact", "heuristic", "auto"}));
  cmd->add_option("--time-limit", args->time_limit_s, "time budget in seconds (default: none)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--seed", args->seed, "seed of the heuristic");
  cmd->add_option("--node-limit", args->node_limit, "branch-and-bound node limit")->check(CLI::PositiveNumber);
  cmd->callback([args] { runAtsp(*args); });
}

}  // namespace omnitopo::cli
