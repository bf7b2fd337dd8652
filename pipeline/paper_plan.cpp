#include "pipeline/paper_plan.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

#include "common/error.hpp"
#include "continuum/sh/scene_schema.hpp"
#include "pipeline/plan_schema.hpp"

namespace lf::pipeline {

namespace fs = std::filesystem;

namespace {

fs::path relative_to(const fs::path& plan_file, const std::string& p) {
  const fs::path q(p);
  return (q.is_absolute() ? q : plan_file.parent_path() / q).lexically_normal();
}

std::string list_literal(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_real(v[i]);
  return s + "]";
}

// The profile's changes to one sweep file, as --set overrides of its sweep.* keys.
std::vector<std::string> profile_sets(const Scene& plan, const std::string& prof, const fs::path& sweep_file) {
  const Scene raw = Scene::load(granular::sweep::sweep_schema(), sweep_file);
  std::vector<std::string> sets;
  if (const double d = plan.real(prof + ".duration"); d > 0) {
    sets.push_back("sweep.duration=" + toml_real(d));
    sets.push_back("sweep.near.duration=" + toml_real(d));
  }
  if (const auto k = plan.integer(prof + ".seeds"); k > 0) {
    sets.push_back(fmt::format("sweep.seeds={}", std::min<std::int64_t>(k, raw.integer("sweep.seeds"))));
    if (const auto n = raw.integer("sweep.near.seeds"); n > 0)
      sets.push_back(fmt::format("sweep.near.seeds={}", std::min<std::int64_t>(k, n)));
  }
  if (const auto k = static_cast<std::size_t>(plan.integer(prof + ".omega_stride")); k > 1) {
    // the n(x,t) figure's frequency stays, so that every box width has its run there
    const std::vector<double> keep{plan.real("report.spacetime_omega")};
    sets.push_back("sweep.omega=" + list_literal(every_kth(raw.real_list("sweep.omega"), k, keep)));
    sets.push_back("sweep.near.omega=" + list_literal(every_kth(raw.real_list("sweep.near.omega"), k, keep)));
  }
  return sets;
}

std::string stem_of(const fs::path& f) { return f.stem().string(); }

}  // namespace

std::vector<double> every_kth(const std::vector<double>& v, std::size_t k, const std::vector<double>& keep) {
  if (k <= 1 || v.size() <= 2) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (i % k == 0 || i + 1 == v.size() || std::find(keep.begin(), keep.end(), v[i]) != keep.end())
      out.push_back(v[i]);
  return out;
}

PaperPlan load_paper_plan(const fs::path& file, const std::string& profile, const std::vector<std::string>& sets,
                          const fs::path& out) {
  if (std::error_code ec; !fs::exists(file, ec))
    throw InputError(fmt::format("no such paper plan '{}'", file.string()));
  PaperPlan p;
  p.file = file;
  p.scene = Scene::load(paper_plan_schema(), file, sets);
  const Scene& sc = p.scene;
  p.profile = profile.empty() ? sc.str("plan.profile") : profile;
  if (p.profile != "quick" && p.profile != "full")
    throw InputError(fmt::format("--profile '{}': allowed are quick and full", p.profile));
  p.out_dir = out.empty() ? fs::path("out/paper") / p.profile : out;
  const std::string& pr = p.profile;
  if (sc.string_list("plan.sweeps").empty())
    throw InputError(fmt::format("{}: plan.sweeps lists no sweep file", file.string()));
  std::set<std::string> names;
  for (const auto& s : sc.string_list("plan.sweeps")) {
    const fs::path f = relative_to(file, s);
    if (std::error_code ec; !fs::exists(f, ec))
      throw InputError(fmt::format("{}: plan.sweeps: no such sweep file '{}' (given as '{}')", file.string(),
                                   f.string(), s));
    SweepStage st{.name = stem_of(f), .file = f, .plan = {}};
    if (!names.insert(st.name).second)
      throw InputError(fmt::format("{}: plan.sweeps: two sweeps named '{}' (each runs into OUT/sweeps/<name>)",
                                   file.string(), st.name));
    try {
      st.plan = granular::sweep::load_plan(f, profile_sets(sc, pr, f));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: plan.sweeps '{}' with the {} profile: {}", file.string(), s, pr, e.what()));
    }
    st.plan.out_dir = p.out_dir / "sweeps" / st.name;
    if (const double t = sc.real(pr + ".transient"); t > 0) {
      st.plan.sets.push_back("observe.transient=" + toml_real(t));
      if (st.plan.continued_transient > t) st.plan.continued_transient = t;
    }
    for (const auto& pt : st.plan.points) {
      const Scene ps = st.plan.scene_of(pt);
      if (!(ps.real("observe.transient") < ps.real("run.duration")))
        throw InputError(fmt::format("{}: sweep '{}' point {} with the {} profile: observe.transient = {} is not "
                                     "below run.duration = {} (set {}.transient)",
                                     file.string(), st.name, pt.name, pr, ps.real("observe.transient"),
                                     ps.real("run.duration"), pr));
    }
    p.sweeps.push_back(std::move(st));
  }
  for (const auto& s : sc.string_list("plan.sh")) {
    const fs::path f = relative_to(file, s);
    if (std::error_code ec; !fs::exists(f, ec))
      throw InputError(fmt::format("{}: plan.sh: no such scene file '{}' (given as '{}')", file.string(),
                                   f.string(), s));
    std::vector<std::string> shs;
    if (const double t = sc.real(pr + ".sh_time"); t > 0) shs.push_back("run.time=" + toml_real(t));
    ShStage st{.name = stem_of(f), .file = f, .scene = Scene::load(sh::scene_schema(), f, shs), .out = {}};
    if (st.scene.real("run.burn_in") >= st.scene.real("run.time"))
      throw InputError(fmt::format("{}: plan.sh '{}' with the {} profile: run.burn_in = {} is not below run.time "
                                   "= {} (set {}.sh_time)",
                                   file.string(), s, pr, st.scene.real("run.burn_in"), st.scene.real("run.time"), pr));
    if (!names.insert("sh_" + st.name).second)
      throw InputError(fmt::format("{}: plan.sh: two scenes named '{}'", file.string(), st.name));
    st.out = p.continuum_dir() / ("sh_" + st.name + ".h5");
    p.sh.push_back(std::move(st));
  }
  const auto lr = sc.integer(pr + ".langevin_realisations");
  p.langevin_realisations = lr > 0 ? lr : sc.integer("langevin.realisations");
  const double lt = sc.real(pr + ".langevin_time");
  p.langevin_time = lt > 0 ? lt : sc.real("langevin.time");
  const auto b = sc.integer(pr + ".bootstrap");
  p.bootstrap = static_cast<int>(b >= 0 ? b : sc.integer("report.bootstrap"));
  p.note = sc.str(pr + ".note");
  return p;
}

}  // namespace lf::pipeline
