#include "pipeline/cost.hpp"

#include <algorithm>
#include <map>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/json_file.hpp"
#include "granular/scene_limits.hpp"

namespace lf::pipeline {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A finished point's row, or null (none, or unreadable: then it is simply not finished).
json finished_row(const SweepStage& s, const granular::sweep::Point& p) {
  const fs::path r = s.plan.out_dir / p.name / "result.json";
  return try_read_json_file(r).value_or(json(nullptr));
}

double num(const json& j, const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0; }

}  // namespace

json estimate_cost(const PaperPlan& plan, int workers) {
  workers = std::max(1, workers);
  json out;
  out["sweeps"] = json::array();
  double events = 0, cpu = 0, longest_chain = 0;
  for (const auto& s : plan.sweeps) {
    std::vector<double> e_rate, r_rate;
    std::vector<json> rows(s.plan.points.size());
    std::size_t finished = 0;
    for (std::size_t i = 0; i < s.plan.points.size(); ++i) {
      rows[i] = finished_row(s, s.plan.points[i]);
      if (rows[i].is_null()) continue;
      ++finished;
      const double ev = num(rows[i], "events"), t = num(rows[i], "t_end"), w = num(rows[i], "wall_seconds"),
                   n = num(rows[i], "n_particles");
      if (ev > 0 && t > 0 && n > 0) e_rate.push_back(ev / (n * t));
      if (ev > 0 && w > 0) r_rate.push_back(ev / w);
    }
    const bool measured = !e_rate.empty() && !r_rate.empty();
    const double e = measured ? median(e_rate) : plan.scene.real("cost.events_per_sphere_time");
    const double r = measured ? median(r_rate) : plan.scene.real("cost.events_per_second");
    double s_events = 0, s_bytes = 0, spheres = 0;
    std::map<std::size_t, double> chain_seconds;
    for (std::size_t i = 0; i < s.plan.points.size(); ++i) {
      const Scene sc = s.plan.scene_of(s.plan.points[i]);
      const auto z = granular::estimate_scene_sizes(sc);
      spheres = std::max(spheres, z.spheres);
      if (!rows[i].is_null()) continue;
      const double d = sc.real("run.duration");
      const double ev = z.spheres * d * e;
      s_events += ev;
      s_bytes += z.output_bytes_per_time * d;
      chain_seconds[s.plan.points[i].chain] += ev / r;
    }
    for (const auto& [c, sec] : chain_seconds) longest_chain = std::max(longest_chain, sec);
    events += s_events;
    cpu += s_events / r;
    out["sweeps"].push_back({{"name", s.name},
                             {"file", s.file.string()},
                             {"out", s.plan.out_dir.string()},
                             {"points", s.plan.points.size()},
                             {"finished", finished},
                             {"remaining", s.plan.points.size() - finished},
                             {"spheres", spheres},
                             {"events", s_events},
                             {"cpu_hours", s_events / r / 3600.0},
                             {"rates_from", measured ? "its finished points" : "the plan's [cost]"},
                             {"events_per_sphere_time", e},
                             {"events_per_second", r},
                             {"output_gb_uncompressed", s_bytes / 1e9}});
  }
  double lsteps = 0, shsteps = 0;
  lsteps = static_cast<double>(plan.langevin_realisations) * plan.langevin_time / plan.scene.real("langevin.dt");
  for (const auto& s : plan.sh) shsteps += s.scene.real("run.time") / s.scene.real("run.dt");
  out["events"] = events;
  out["cpu_hours"] = cpu / 3600.0;
  out["workers"] = workers;
  out["wall_hours"] = std::max(cpu / workers, longest_chain) / 3600.0;
  out["langevin_steps_per_ensemble"] = lsteps;
  out["sh_steps"] = shsteps;
  out["profile"] = plan.profile;
  return out;
}

json spent_cost(const PaperPlan& plan) {
  json out;
  out["sweeps"] = json::array();
  double wall = 0, events = 0;
  for (const auto& s : plan.sweeps) {
    double w = 0, ev = 0, t = 0;
    std::size_t n = 0;
    for (const auto& p : s.plan.points) {
      const json row = finished_row(s, p);
      if (row.is_null()) continue;
      ++n;
      w += num(row, "wall_seconds");
      ev += num(row, "events");
      t += num(row, "t_end");
    }
    wall += w;
    events += ev;
    out["sweeps"].push_back({{"name", s.name},
                             {"finished", n},
                             {"events", ev},
                             {"time_units", t},
                             {"cpu_hours", w / 3600.0}});
  }
  out["events"] = events;
  out["cpu_hours"] = wall / 3600.0;
  return out;
}

}  // namespace lf::pipeline
