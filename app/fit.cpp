// leidenfrost fit: the noise intensity (eta of the cubic, sigma of the quintic amplitude
// equation) from <A_c>(eps) by weighted least squares, or (eps, D) from raw samples of |a|
// by maximum likelihood with the exact P_s. A thin layer over lf_fitting (docs/fitting.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/block_average.hpp"
#include "common/error.hpp"
#include "common/text_file.hpp"
#include "fitting/fit_summary.hpp"
#include "fitting/samples.hpp"

namespace lf::app {

namespace {

struct FitCli {
  CommonOptions common;
  std::string model = "both";
  std::string data, samples, boundary, branch, out;
  double omega_c = std::nan("");
  bool free_omega_c = false, free_scale = false;
  int bootstrap = 200;
  std::size_t skip = 0, thin = 1;
  bool independent = false;
  std::uint64_t seed = 1;
};

void write_json_file(const std::string& path, const nlohmann::json& j) { write_text_atomic(path, j.dump(2) + "\n"); }

void print_amplitude_fits(const fitting::AmplitudeFits& f) {
  for (const auto& x : f.fits) {
    const char* p = fitting::noise_name(x.model);
    fmt::print("{:8s} {} = {:.4g} +- {:.2g}", stationary::name(x.model), p, x.D, x.D_err);
    if (x.bootstrap_samples > 0 && x.D_err_bootstrap >= 0)
      fmt::print(" (bootstrap {:.2g}, {} replicates)", x.D_err_bootstrap, x.bootstrap_samples);
    if (x.has_omega_c)
      fmt::print("  omega_c = {:.5g} +- {:.2g}", x.omega_c, x.omega_c_err);
    if (x.has_scale) fmt::print("  scale s = {:.4g} +- {:.2g}", x.scale, x.scale_err);
    fmt::print("  chi2/dof = {:.4g}/{}  AIC = {:.4g}  BIC = {:.4g}{}\n", x.chi2, x.dof, x.aic,
               x.bic, x.weighted ? "" : "  (unweighted: no A_err)");
  }
  if (!f.preferred.empty()) fmt::print("preferred: {}\n", f.preferred);
}

void print_sample_fits(const fitting::SampleFits& f) {
  for (const auto& x : f.fits)
    fmt::print("{:8s} eps = {:.4g} +- {:.2g}  {} = {:.4g} +- {:.2g}  (corr {:.2f})  log L = "
               "{:.6g}  n = {} (n_eff {:.0f})  AIC = {:.6g}\n",
               stationary::name(x.model), x.eps, x.eps_err, fitting::noise_name(x.model), x.D,
               x.D_err, x.corr_eps_D, x.log_likelihood, x.n, x.n_eff, x.aic);
  for (const auto& [m, why] : f.failed) fmt::print("{:8s} no maximum-likelihood fit: {}\n", m, why);
  if (!f.preferred.empty()) fmt::print("preferred: {}\n", f.preferred);
}

void run_fit(const FitCli& o) {
  const auto models = fitting::models_from_option(o.model);
  if (o.data.empty() == o.samples.empty())
    throw InputError("give exactly one of --data FILE (a fit of <A_c>(eps)) or --samples "
                     "FILE[:DATASET] (a maximum-likelihood fit of raw |a|)");
  nlohmann::json j;
  if (!o.data.empty()) {
    const bool given_wc = !std::isnan(o.omega_c);
    if (given_wc && o.free_omega_c)
      throw InputError("--omega-c and --free-omega-c exclude each other");
    if (o.independent || o.skip || o.thin != 1)
      throw InputError("--independent, --skip and --thin apply to --samples, not --data");
    if (given_wc && !(o.omega_c > 0))
      throw InputError(fmt::format("--omega-c = {} must be > 0", o.omega_c));
    if (o.bootstrap < 0 || o.bootstrap > 100000)
      throw InputError(fmt::format("--bootstrap = {} is out of range [0, 100000]", o.bootstrap));
    fitting::DataSelection sel;
    sel.want_omega = given_wc || o.free_omega_c;
    sel.boundary = o.boundary;
    sel.branch = o.branch;
    const auto d = fitting::load_amplitude_data(o.data, sel);
    fitting::FitOptions fo;
    fo.free_omega_c = o.free_omega_c;
    fo.omega_c = given_wc ? o.omega_c : 0.0;
    fo.free_scale = o.free_scale;
    spdlog::info("fitting {} point(s) of {} ({}){}", d.size(), o.data,
                 d.weighted() ? "weighted by A_err" : "unweighted: no A_err column",
                 given_wc ? fmt::format(", omega_c = {}", o.omega_c)
                          : (o.free_omega_c ? ", omega_c fitted" : ""));
    const auto fits = fitting::fit_amplitudes(d, models, fo, o.bootstrap, o.seed);
    j = fitting::to_json(fits);
    if (!o.common.json) print_amplitude_fits(fits);
  } else {
    if (!std::isnan(o.omega_c) || o.free_omega_c || o.free_scale || !o.boundary.empty() || !o.branch.empty())
      throw InputError("--omega-c, --free-omega-c, --free-scale, --boundary and --branch apply to --data, not "
                       "--samples");
    const auto spec = fitting::parse_sample_spec(o.samples);
    const auto all = fitting::load_samples(spec);
    if (o.thin < 1) throw InputError("--thin must be >= 1");
    if (o.skip >= all.size())
      throw InputError(fmt::format("--skip {} leaves none of the {} samples of {}", o.skip,
                                   all.size(), o.samples));
    std::vector<double> r;
    for (std::size_t i = o.skip; i < all.size(); i += o.thin) r.push_back(all[i]);
    // A time series (the particles' A_c(t), SH's |a(t)|) is correlated: its errors are those
    // of n_eff = var / err^2 independent samples, err the blocking error of its mean.
    const double n_eff = o.independent ? static_cast<double>(r.size()) : effective_samples(r);
    spdlog::info("maximum-likelihood fit of {} samples from {} (skip {}, thin {}; errors for {:.0f} independent)",
                 r.size(), o.samples, o.skip, o.thin, n_eff);
    const auto fits = fitting::fit_sample_models(r, models, o.samples, n_eff);
    j = fitting::to_json(fits);
    if (!o.common.json) print_sample_fits(fits);
  }
  if (!o.out.empty()) {
    write_json_file(o.out, j);
    spdlog::info("wrote {}", o.out);
  }
  if (o.common.json) emit_json(j);
}

}  // namespace

void register_fit(CLI::App& app) {
  auto o = std::make_shared<FitCli>();
  auto* cmd = app.add_subcommand(
      "fit", "fit the noise intensity: eta (cubic) or sigma (quintic) from <A_c>(eps), or "
             "(eps, D) from samples of |a|");
  cmd->add_option("--model", o->model, "cubic, quintic or both (default both)")
      ->check(CLI::IsMember({"cubic", "quintic", "both"}));
  cmd->add_option("--data", o->data,
                  "CSV (eps or omega, A or A_c_mean, optional A_err or A_c_err) or HDF5 sweep "
                  "summary")
      ->type_name("FILE");
  cmd->add_option("--samples", o->samples,
                  "raw |a| samples for a maximum-likelihood fit: FILE.h5:DATASET or "
                  "FILE.csv[:COLUMN]")
      ->type_name("SPEC");
  cmd->add_option("--omega-c", o->omega_c, "data in omega, with this critical frequency")
      ->type_name("W");
  cmd->add_flag("--free-omega-c", o->free_omega_c, "data in omega, omega_c fitted too");
  cmd->add_flag("--free-scale", o->free_scale,
                "fit the amplitude scale s too: the normal form's a = s A_c (the paper's convention: s = 1)");
  cmd->add_option("--boundary", o->boundary,
                  "keep only rows whose 'boundary' column equals this (sweep summaries)");
  cmd->add_option("--branch", o->branch,
                  "keep only rows whose 'branch' column equals this (sweep summaries with sweep.axes, e.g. "
                  "\"ebc drive.amplitude=0.2\")");
  cmd->add_option("--bootstrap", o->bootstrap,
                  "bootstrap replicates to cross-check the standard errors (0: none)");
  cmd->add_option("--seed", o->seed, "seed of the bootstrap");
  cmd->add_option("--skip", o->skip, "--samples: drop this many leading samples (burn-in)");
  cmd->add_option("--thin", o->thin,
                  "--samples: keep every K-th sample (a time series: K ~ 2 x its autocorrelation "
                  "time in samples makes them nearly independent)")
      ->type_name("K");
  cmd->add_flag("--independent", o->independent,
               "--samples: the samples are independent (an ensemble's final |a|); default: a time series, whose "
               "errors count n_eff = var / (blocking error)^2 samples");
  cmd->add_option("--out", o->out, "also write the JSON summary to this file")->type_name("FILE.json");
  add_common_options(cmd, o->common, /*scene=*/false);
  cmd->callback([o] { run_fit(*o); });
}

}  // namespace lf::app
