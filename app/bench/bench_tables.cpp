#include "omnitopo/app/bench/bench_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "omnitopo/app/report/line_plot.h"

namespace omnitopo::bench {

namespace {
constexpr double kMB = 1024.0 * 1024.0;

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::vector<std::string> scenarioOrder(const std::vector<RunOutcome>& runs) {
  std::vector<std::string> order;
  for (const RunOutcome& r : runs)
    if (std::find(order.begin(), order.end(), r.scenario) == order.end()) order.push_back(r.scenario);
  return order;
}

// Successful runs of one scenario and method (every seed).
std::vector<const RunOutcome*> select(const std::vector<RunOutcome>& runs, const std::string& scenario,
                                      const std::string& method) {
  std::vector<const RunOutcome*> out;
  for (const RunOutcome& r : runs)
    if (r.ok && r.scenario == scenario && r.method == method) out.push_back(&r);
  return out;
}

// Mean over the runs of a number in their reports (per-run medians and means are averaged over seeds).
double over(const std::vector<const RunOutcome*>& rs, const nlohmann::json::json_pointer& key) {
  std::vector<double> v;
  for (const RunOutcome* r : rs)
    if (r->report.contains(key)) v.push_back(r->report.at(key).get<double>());
  return mean(v);
}

nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

const char* kMethods[] = {"topo", "dense"};

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// A row of one table by world and method, or null.
nlohmann::json row(const nlohmann::json& table, const std::string& world, const std::string& method) {
  for (const auto& r : table)
    if (r.value("world", "") == world && r.value("method", "") == method) return r;
  return nullptr;
}

double field(const nlohmann::json& r, const char* key) {
  return r.is_object() && r.contains(key) && r[key].is_number() ? r[key].get<double>() : std::nan("");
}

nlohmann::json verdict(double measured_ok) {
  return std::isnan(measured_ok) ? nlohmann::json(nullptr) : nlohmann::json(measured_ok > 0.0);
}

// The goals, judged on the tables (not asserted anywhere: printed).
nlohmann::json goals(const std::vector<RunOutcome>& runs, const nlohmann::json& t) {
  nlohmann::json out = nlohmann::json::array();
  auto add = [&](const std::string& goal, const std::string& measured, double ok) {
    out.push_back({{"goal", goal}, {"measured", measured}, {"met", verdict(ok)}});
  };
  for (const char* w : {"tunnel", "forest"}) {
    const double topo = field(row(t["time"], w, "topo"), "total_median");
    const double ratio = field(row(t["time"], w, "dense"), "ratio_dense_topo_median");
    add(std::string("topo total <= 0.7 ms median per iteration on ") + w, fixed(topo, 3) + " ms",
        std::isnan(topo) ? topo : (topo <= 0.7 ? 1.0 : -1.0));
    add(std::string(">= 30x below dense (median total) on ") + w, fixed(ratio, 1) + "x",
        std::isnan(ratio) ? ratio : (ratio >= 30.0 ? 1.0 : -1.0));
    const auto topo_runs = select(runs, w, "topo"), dense_runs = select(runs, w, "dense");
    const double cov_t = over(topo_runs, nlohmann::json::json_pointer("/coverage"));
    const double cov_d = over(dense_runs, nlohmann::json::json_pointer("/coverage"));
    const double time_t = over(topo_runs, nlohmann::json::json_pointer("/sim_time_s"));
    const double time_d = over(dense_runs, nlohmann::json::json_pointer("/sim_time_s"));
    // "At least" to within a few voxels: 99.9992 % against 100 % is a handful of cells at a wall, not less explored.
    constexpr double kCoverageSlack = 0.0005;
    add(std::string("topo coverage >= dense (within 0.05 points) on ") + w,
        fixed(100 * cov_t, 2) + " % vs " + fixed(100 * cov_d, 2) + " %",
        std::isnan(cov_t + cov_d) ? std::nan("") : (cov_t >= cov_d - kCoverageSlack ? 1.0 : -1.0));
    // Exploration time compares only when every run of both methods finished (a timed-out run has no time).
    bool all_finished = !topo_runs.empty() && !dense_runs.empty();
    for (const auto* r : topo_runs) all_finished = all_finished && r->report.value("finished", false);
    for (const auto* r : dense_runs) all_finished = all_finished && r->report.value("finished", false);
    add(std::string("topo exploration time <= 0.8x dense on ") + w,
        fixed(time_t, 0) + " s vs " + fixed(time_d, 0) + " s (" + fixed(time_t / time_d, 2) + "x)" +
            (all_finished ? "" : ", not every run finished"),
        !all_finished || std::isnan(time_t + time_d) ? std::nan("") : (time_t <= 0.8 * time_d ? 1.0 : -1.0));
  }
  const nlohmann::json mem = row(t["memory"], "tunnel", "topo");
  const double g = field(mem, "map_graph_mb"), l = field(mem, "map_local_mb");
  add("topo memory on the 120 m tunnel: graph <= 0.05 MB, local grid <= 0.3 MB",
      fixed(g, 3) + " MB + " + fixed(l, 3) + " MB",
      std::isnan(g + l) ? std::nan("") : (g <= 0.05 && l <= 0.3 ? 1.0 : -1.0));
  double c30 = std::nan(""), c240 = std::nan("");
  for (const auto& r : t["scaling"])
    if (r["method"] == "topo") {
      if (r["length_m"].get<double>() == 30.0) c30 = r["total_median_ms"].get<double>();
      if (r["length_m"].get<double>() == 240.0) c240 = r["total_median_ms"].get<double>();
    }
  add("topo per-iteration cost at 240 m within 1.3x of 30 m (median total)",
      fixed(c240, 3) + " / " + fixed(c30, 3) + " ms = " + fixed(c240 / c30, 2) + "x",
      std::isnan(c30 + c240) ? std::nan("") : (c240 <= 1.3 * c30 ? 1.0 : -1.0));
  return out;
}
}  // namespace

nlohmann::json benchTables(const std::vector<RunOutcome>& runs, const std::map<std::string, long>& sim_rss_kb) {
  using P = nlohmann::json::json_pointer;
  nlohmann::json memory = nlohmann::json::array(), time = nlohmann::json::array(), outcome = nlohmann::json::array(),
                 scaling = nlohmann::json::array();
  for (const std::string& sc : scenarioOrder(runs)) {
    std::map<std::string, nlohmann::json> time_rows;
    for (const char* m : kMethods) {
      const auto rs = select(runs, sc, m);
      if (rs.empty()) continue;
      std::vector<double> rss;
      for (const RunOutcome* r : rs) rss.push_back(static_cast<double>(r->peak_rss_kb) / 1024.0);
      const auto sim = sim_rss_kb.find(sc);
      const double sim_mb = sim == sim_rss_kb.end() ? std::nan("") : static_cast<double>(sim->second) / 1024.0;
      memory.push_back({{"world", sc},
                        {"method", m},
                        {"runs", rs.size()},
                        {"map_graph_mb", num(over(rs, P("/memory_bytes/graph")) / kMB)},
                        {"map_local_mb", num(over(rs, P("/memory_bytes/local_grid")) / kMB)},
                        {"map_total_mb", num(over(rs, P("/memory_bytes/total_map")) / kMB)},
                        {"peak_rss_mb", num(mean(rss))},
                        {"simulator_rss_mb", num(sim_mb)},
                        {"policy_rss_mb", num(mean(rss) - sim_mb)}});
      nlohmann::json row = {{"world", sc}, {"method", m}, {"runs", rs.size()}};
      for (const char* part : {"map_update", "global_path", "local_traj", "total"})
        for (const char* stat : {"median", "mean"})
          row[std::string(part) + "_" + stat] = num(over(rs, P(std::string("/timing_ms/") + part + "/" + stat)));
      time_rows[m] = row;
    }
    if (time_rows.count("topo") && time_rows.count("dense"))
      for (const char* stat : {"median", "mean"}) {
        const std::string k = std::string("total_") + stat;
        const double t = time_rows["topo"][k].is_number() ? time_rows["topo"][k].get<double>() : std::nan("");
        const double d = time_rows["dense"][k].is_number() ? time_rows["dense"][k].get<double>() : std::nan("");
        time_rows["dense"][std::string("ratio_dense_topo_") + stat] = num(d / t);
      }
    for (const char* m : kMethods)
      if (time_rows.count(m)) time.push_back(time_rows[m]);
  }
  for (const RunOutcome& r : runs) {
    nlohmann::json row = {{"world", r.scenario}, {"method", r.method},
                          {"seed", r.seed},      {"ok", r.ok},
                          {"wall_s", r.wall_s},  {"peak_rss_mb", static_cast<double>(r.peak_rss_kb) / 1024.0}};
    if (r.ok) {
      for (const char* k : {"finished", "timed_out", "sim_time_s", "path_length_m", "coverage", "collisions",
                            "iterations", "explored_volume_m3"})
        row[k] = r.report.at(k);
    } else {
      row["error"] = r.error;
    }
    outcome.push_back(row);
  }
  std::set<double> lengths;
  for (const RunOutcome& r : runs)
    if (r.tunnel_length_m > 0.0) lengths.insert(r.tunnel_length_m);
  for (double L : lengths)
    for (const char* m : kMethods)
      for (const RunOutcome& r : runs)
        if (r.ok && r.tunnel_length_m == L && r.method == m && r.seed == 1) {
          scaling.push_back({{"length_m", L},
                             {"method", m},
                             {"world", r.scenario},
                             {"total_median_ms", r.report.at(P("/timing_ms/total/median"))},
                             {"total_mean_ms", r.report.at(P("/timing_ms/total/mean"))},
                             {"map_graph_mb", r.report.at(P("/memory_bytes/graph")).get<double>() / kMB},
                             {"map_local_mb", r.report.at(P("/memory_bytes/local_grid")).get<double>() / kMB},
                             {"coverage", r.report.at("coverage")},
                             {"finished", r.report.at("finished")}});
          break;
        }
  nlohmann::json tables = {{"memory", memory}, {"time", time}, {"runs", outcome}, {"scaling", scaling}};
  tables["goals"] = goals(runs, tables);
  return tables;
}

namespace {
std::string fmt(const nlohmann::json& v, const char* f = "%.3f") {
  if (!v.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}
}  // namespace

std::string benchMarkdown(const nlohmann::json& t, const nlohmann::json& header) {
  std::string md = "# omnitopo bench" + std::string(header.value("quick", false) ? " (quick)" : "") + "\n\n";
  if (!header.value("complete", true))
    md += "**Incomplete: " + std::to_string(header.value("runs_done", 0)) + " of " +
          std::to_string(header.value("runs_planned", 0)) + " runs done so far.**\n\n";
  md += "Machine: " + header.value("machine", std::string("?")) + "; date " + header.value("date", std::string("?")) +
        "; " + std::to_string(header.value("jobs", 1)) + " run(s) at a time, each in its own forked process" +
        (header.value("max_sim_time_s", 0.0) > 0.0
             ? "; every run capped at " + std::to_string(static_cast<int>(header.value("max_sim_time_s", 0.0))) +
                   " s of sim time"
             : "") +
        ".\n\n";
  md += "## Table I: map memory (MB, from the structures' capacities) and peak RSS\n\n";
  md +=
      "topo: graph + local structures (descriptor, trajectory); dense: occupancy grid + frontier + flight slice, "
      "+ local buffers. Peak RSS is the child process's ru_maxrss; `simulator` is a child that only built the "
      "world, ground truth and coverage sets, and `policy` the difference.\n\n";
  md += "| world | method | map graph | map local | map total | peak RSS | simulator | policy |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t["memory"])
    md += "| " + r["world"].get<std::string>() + " | " + r["method"].get<std::string>() + " | " +
          fmt(r["map_graph_mb"]) + " | " + fmt(r["map_local_mb"]) + " | " + fmt(r["map_total_mb"]) + " | " +
          fmt(r["peak_rss_mb"], "%.1f") + " | " + fmt(r["simulator_rss_mb"], "%.1f") + " | " +
          fmt(r["policy_rss_mb"], "%.1f") + " |\n";
  md += "\n## Table II: ms per planning iteration (every frame is one iteration), median / mean\n\n";
  md += "Per run, then averaged over the seeds. Ratio: dense total / topo total of this bench run.\n\n";
  md +=
      "| world | method | map update | global path | local traj | total | dense/topo "
      "|\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : t["time"]) {
    auto pair = [&](const std::string& p) { return fmt(r[p + "_median"]) + " / " + fmt(r[p + "_mean"]); };
    const std::string ratio =
        r.contains("ratio_dense_topo_median")
            ? fmt(r["ratio_dense_topo_median"], "%.1f") + "x / " + fmt(r["ratio_dense_topo_mean"], "%.1f") + "x"
            : "";
    md += "| " + r["world"].get<std::string>() + " | " + r["method"].get<std::string>() + " | " + pair("map_update") +
          " | " + pair("global_path") + " | " + pair("local_traj") + " | " + pair("total") + " | " + ratio + " |\n";
  }
  md +=
      "\n## Runs\n\n| world | method | seed | finished | exploration time s | path m | coverage % | collisions | "
      "iterations | wall s |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t["runs"]) {
    if (!r["ok"].get<bool>()) {
      md += "| " + r["world"].get<std::string>() + " | " + r["method"].get<std::string>() + " | " +
            std::to_string(r["seed"].get<std::uint64_t>()) + " | failed: " + r["error"].get<std::string>() +
            " | | | | | | |\n";
      continue;
    }
    md += "| " + r["world"].get<std::string>() + " | " + r["method"].get<std::string>() + " | " +
          std::to_string(r["seed"].get<std::uint64_t>()) + " | " +
          (r["finished"].get<bool>() ? "yes" : (r["timed_out"].get<bool>() ? "timed out" : "no")) + " | " +
          fmt(r["sim_time_s"], "%.1f") + " | " + fmt(r["path_length_m"], "%.1f") + " | " +
          fmt(nlohmann::json(100.0 * r["coverage"].get<double>()), "%.1f") + " | " +
          std::to_string(r["collisions"].get<std::size_t>()) + " | " +
          std::to_string(r["iterations"].get<std::size_t>()) + " | " + fmt(r["wall_s"], "%.0f") + " |\n";
  }
  md +=
      "\n## Scaling: tunnels of growing length (seed 1)\n\n| length m | method | total median ms | total mean ms | "
      "map graph MB | map local MB | coverage % | finished |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t["scaling"])
    md += "| " + fmt(r["length_m"], "%.0f") + " | " + r["method"].get<std::string>() + " | " +
          fmt(r["total_median_ms"]) + " | " + fmt(r["total_mean_ms"]) + " | " + fmt(r["map_graph_mb"]) + " | " +
          fmt(r["map_local_mb"]) + " | " + fmt(nlohmann::json(100.0 * r["coverage"].get<double>()), "%.1f") + " | " +
          (r["finished"].get<bool>() ? "yes" : "no") + " |\n";
  if (t.contains("goals")) {
    md += "\n## Goals (issue 6)\n\n| goal | measured | met |\n|---|---|---|\n";
    for (const auto& g : t["goals"])
      md += "| " + g["goal"].get<std::string>() + " | " + g["measured"].get<std::string>() + " | " +
            (g["met"].is_boolean() ? (g["met"].get<bool>() ? "yes" : "**no**") : "not measured") + " |\n";
  }
  if (t.contains("plots")) {
    md += "\n## Coverage and explored volume over time\n\n";
    for (const auto& f : t["plots"]) md += "![" + f.get<std::string>() + "](" + f.get<std::string>() + ")\n";
  }
  return md;
}

Result<std::vector<std::string>> benchPlots(const std::vector<RunOutcome>& runs, const std::string& dir) {
  std::vector<std::string> files;
  for (const std::string& sc : scenarioOrder(runs)) {
    report::LinePlot cov, vol;
    cov.title = sc + ": coverage";
    vol.title = sc + ": explored volume";
    cov.x_label = vol.x_label = "sim time [s]";
    cov.y_label = "coverage [%]";
    vol.y_label = "explored volume [m³]";
    cov.y_range = report::AxisRange{0.0, 100.0};
    for (const char* m : kMethods)
      for (const RunOutcome* r : select(runs, sc, m)) {
        if (r->progress.size() < 2) continue;
        report::Series c, v;
        c.name = v.name = std::string(m) + " s" + std::to_string(r->seed);
        c.dashed = v.dashed = std::string(m) == "dense";
        for (const auto& row : r->progress) {
          c.x.push_back(row[0]);
          c.y.push_back(100.0 * row[1]);
          v.x.push_back(row[0]);
          v.y.push_back(row[2]);
        }
        cov.series.push_back(c);
        vol.series.push_back(v);
      }
    if (cov.series.empty()) continue;
    const std::string file = "progress_" + sc + ".png";
    if (Status s = report::plotPanels({cov, vol}, dir + "/" + file); !s) return s.error();
    files.push_back(file);
  }
  return files;
}

}  // namespace omnitopo::bench
