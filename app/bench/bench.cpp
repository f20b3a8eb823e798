#include "omnitopo/app/bench/bench.h"

#include <sys/resource.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "omnitopo/app/bench/bench_tables.h"
#include "omnitopo/harness/clock.h"

namespace omnitopo::bench {

std::vector<Scenario> benchScenarios(bool quick, const std::string& data_dir) {
  std::vector<Scenario> out;
  if (quick) {
    out.push_back({"corridor", WorldSpec{"corridor", 0.0}, {1}, 60.0, 0.0});
    out.push_back({"tunnel_30m", WorldSpec{"tunnel", 30.0}, {1}, 90.0, 30.0});
    return out;
  }
  out.push_back({"tunnel", WorldSpec{"tunnel", 0.0}, {1, 2, 3}, 1800.0, 120.0});
  out.push_back({"forest", WorldSpec{"forest", 0.0}, {1, 2, 3}, 1800.0, 0.0});
  std::vector<std::filesystem::path> worlds;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(data_dir) / "worlds", ec))
    if (e.path().extension() == ".yaml") worlds.push_back(e.path());
  std::sort(worlds.begin(), worlds.end());
  for (const auto& w : worlds) out.push_back({w.stem().string(), WorldSpec{w.string(), 0.0}, {1}, 1800.0, 0.0});
  for (double L : {30.0, 60.0, 240.0})
    out.push_back({"tunnel_" + std::to_string(static_cast<int>(L)) + "m", WorldSpec{"tunnel", L}, {1}, 3600.0, L});
  return out;
}

namespace {

struct Job {
  std::string scenario;
  double tunnel_length_m = 0.0;
  bool simulator_only = false;
  MethodRun run;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string machine() {
  std::string model;
  std::istringstream cpu(readFile("/proc/cpuinfo"));
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  utsname u{};
  uname(&u);
  return model + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores, " + u.sysname + " " + u.release;
}

std::string utcDate() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

// Runs the job in this (child) process and exits with 0 or 1 (the message in error.txt).
[[noreturn]] void childMain(const Job& job) {
  std::filesystem::create_directories(job.run.out_dir);
  const std::string error = [&]() -> std::string {
    if (job.simulator_only) {
      auto r = buildSimulatorOnly(job.run);
      return r.ok() ? "" : r.error().describe();
    }
    double next = 300.0;  // a line per 300 s of sim time, so that long runs show they are alive
    auto progress = [&](double t, double coverage) {
      if (t < next) return;
      next += 300.0;
      std::fprintf(stderr, "    %s %s s%llu: sim %.0f s, coverage %.1f%%\n", job.scenario.c_str(),
                   job.run.method.c_str(), static_cast<unsigned long long>(job.run.seed), t, 100.0 * coverage);
    };
    auto r = runMethod(job.run, progress);
    return r.ok() ? "" : r.error().describe();
  }();
  if (!error.empty()) std::ofstream(job.run.out_dir + "/error.txt") << error << "\n";
  std::_Exit(error.empty() ? 0 : 1);
}

RunOutcome collect(const Job& job, int status, const rusage& ru, double wall_s) {
  RunOutcome o;
  o.scenario = job.scenario;
  o.method = job.run.method;
  o.seed = job.run.seed;
  o.tunnel_length_m = job.tunnel_length_m;
  o.peak_rss_kb = ru.ru_maxrss;
  o.wall_s = wall_s;
  const std::string dir = job.run.out_dir;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    o.error =
        WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status)) : readFile(dir + "/error.txt");
    while (!o.error.empty() && o.error.back() == '\n') o.error.pop_back();
    return o;
  }
  if (job.simulator_only) {
    o.ok = true;
    return o;
  }
  try {
    o.report = nlohmann::json::parse(readFile(dir + "/report.json"));
  } catch (const nlohmann::json::exception& e) {
    o.error = std::string("report.json: ") + e.what();
    return o;
  }
  std::istringstream csv(readFile(dir + "/progress.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::array<double, 3> row{};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &row[0], &row[1], &row[2]) == 3) o.progress.push_back(row);
  }
  o.ok = true;
  return o;
}

Status writeOutputs(const BenchOptions& o, const std::vector<Job>& jobs, const std::vector<RunOutcome>& outcomes,
                    const std::map<std::string, long>& sim_rss, bool complete) {
  // Children finish in any order with jobs > 1: report them in job order.
  std::vector<RunOutcome> ordered;
  for (const Job& j : jobs)
    for (const RunOutcome& r : outcomes)
      if (!j.simulator_only && r.scenario == j.scenario && r.method == j.run.method && r.seed == j.run.seed)
        ordered.push_back(r);
  std::size_t planned = 0;
  for (const Job& j : jobs) planned += j.simulator_only ? 0 : 1;
  const nlohmann::json header = {{"machine", machine()},
                                 {"date", utcDate()},
                                 {"quick", o.quick},
                                 {"jobs", o.jobs},
                                 {"max_sim_time_s", o.max_sim_time_s},
                                 {"complete", complete},
                                 {"runs_done", ordered.size()},
                                 {"runs_planned", planned}};
  nlohmann::json tables = benchTables(ordered, sim_rss);
  auto plots = benchPlots(ordered, o.out_dir);
  if (!plots.ok()) return plots.error();
  tables["plots"] = plots.value();
  nlohmann::json runs = nlohmann::json::array();
  for (const RunOutcome& r : ordered) {
    nlohmann::json j = r.ok ? r.report : nlohmann::json{{"world", r.scenario}, {"method", r.method}, {"seed", r.seed}};
    j["scenario"] = r.scenario;
    j["peak_rss_mb"] = static_cast<double>(r.peak_rss_kb) / 1024.0;
    j["wall_s"] = r.wall_s;
    if (!r.ok) j["error"] = r.error;
    runs.push_back(j);
  }
  {
    std::ofstream out(o.out_dir + "/bench.json");
    if (!out) return Error{"cannot write", o.out_dir + "/bench.json"};
    out << nlohmann::json{{"header", header}, {"runs", runs}, {"tables", tables}}.dump(2) << "\n";
  }
  std::ofstream md(o.out_dir + "/bench.md");
  if (!md) return Error{"cannot write", o.out_dir + "/bench.md"};
  md << benchMarkdown(tables, header);
  return Ok{};
}

}  // namespace

explore::RunConfig followerRunConfig() {
  explore::RunConfig rc = explore::defaultRunConfig();
  rc.explorer.local_motion = planner::LocalMotion::Follower;
  return rc;
}

Status runBench(const BenchOptions& o) {
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir + "/runs", ec);
  if (ec) return Error{"cannot create: " + ec.message(), o.out_dir};
  // Every scenario's first seed first, the other seeds after: a run cut short still has every world.
  std::vector<Job> jobs, later;
  for (const Scenario& sc : benchScenarios(o.quick, o.data_dir)) {
    MethodRun base;
    base.world = sc.world;
    base.config = o.config;
    base.config.sim.max_sim_time_s =
        o.max_sim_time_s > 0.0 ? std::min(o.max_sim_time_s, sc.max_sim_time_s) : sc.max_sim_time_s;
    base.seed = sc.seeds.front();
    base.method = "none";
    base.out_dir = o.out_dir + "/runs/" + sc.name + "_simulator";
    jobs.push_back({sc.name, sc.tunnel_length_m, true, base});
    for (std::uint64_t seed : sc.seeds)
      for (const char* method : {"topo", "dense"}) {
        MethodRun r = base;
        r.seed = seed;
        r.method = method;
        r.out_dir = o.out_dir + "/runs/" + sc.name + "_" + method + "_s" + std::to_string(seed);
        (seed == sc.seeds.front() ? jobs : later).push_back({sc.name, sc.tunnel_length_m, false, r});
      }
  }
  jobs.insert(jobs.end(), later.begin(), later.end());
  std::vector<RunOutcome> outcomes;
  std::map<std::string, long> sim_rss;
  std::map<pid_t, std::pair<std::size_t, double>> running;  // pid -> job, start time
  std::size_t next = 0, done = 0;
  const double t_start = harness::steadySeconds();
  while (done < jobs.size()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < std::max(1, o.jobs)) {
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = fork();
      if (pid < 0) return Error{"fork failed", "bench"};
      if (pid == 0) childMain(jobs[next]);
      running[pid] = {next++, harness::steadySeconds()};
    }
    int status = 0;
    rusage ru{};
    const pid_t pid = wait4(-1, &status, 0, &ru);
    if (pid < 0) return Error{"wait4 failed", "bench"};
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& job = jobs[it->second.first];
    RunOutcome out = collect(job, status, ru, harness::steadySeconds() - it->second.second);
    running.erase(it);
    ++done;
    if (job.simulator_only) {
      if (out.ok) sim_rss[job.scenario] = out.peak_rss_kb;
      std::fprintf(stderr, "[%zu/%zu %4.0f s] %s simulator only: peak RSS %.1f MB%s\n", done, jobs.size(),
                   harness::steadySeconds() - t_start, job.scenario.c_str(),
                   static_cast<double>(out.peak_rss_kb) / 1024.0, out.ok ? "" : (" FAILED: " + out.error).c_str());
      continue;
    }
    if (out.ok)
      std::fprintf(stderr,
                   "[%zu/%zu %4.0f s] %s %s s%llu: %s, coverage %.1f%%, sim %.0f s, %.3f ms median, %.0f s wall\n",
                   done, jobs.size(), harness::steadySeconds() - t_start, job.scenario.c_str(), job.run.method.c_str(),
                   static_cast<unsigned long long>(job.run.seed),
                   out.report["finished"].get<bool>() ? "finished" : "not finished",
                   100.0 * out.report["coverage"].get<double>(), out.report["sim_time_s"].get<double>(),
                   out.report["timing_ms"]["total"]["median"].get<double>(), out.wall_s);
    else
      std::fprintf(stderr, "[%zu/%zu %4.0f s] %s %s s%llu FAILED: %s\n", done, jobs.size(),
                   harness::steadySeconds() - t_start, job.scenario.c_str(), job.run.method.c_str(),
                   static_cast<unsigned long long>(job.run.seed), out.error.c_str());
    outcomes.push_back(std::move(out));
    // Written after every run, so that a bench cut short leaves the tables of what it finished.
    if (Status s = writeOutputs(o, jobs, outcomes, sim_rss, done == jobs.size()); !s) return s;
  }
  std::fprintf(stderr, "bench: %zu runs in %.0f s -> %s/bench.md, bench.json\n", outcomes.size(),
               harness::steadySeconds() - t_start, o.out_dir.c_str());
  return Ok{};
}

}  // namespace omnitopo::bench
