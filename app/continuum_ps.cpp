// leidenfrost continuum ps: the exact stationary distribution of the amplitude equation.
#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/text_file.hpp"
#include "continuum/stationary/stationary.hpp"

namespace lf::app {

namespace {

struct PsOptions {
  CommonOptions common;
  std::string model = "cubic";
  double eps = 0;
  double eta = std::nan("");
  double sigma = std::nan("");
  std::string table;
  std::string out;
  int points = 401;
};

void run_ps(const PsOptions& o) {
  const auto m = stationary::model_from_name(o.model);
  const bool cubic = m == stationary::Model::Cubic;
  const double D = cubic ? o.eta : o.sigma;
  if (cubic && !std::isnan(o.sigma)) throw InputError("--sigma belongs to the quintic model; the cubic one takes --eta");
  if (!cubic && !std::isnan(o.eta)) throw InputError("--eta belongs to the cubic model; the quintic one takes --sigma");
  if (std::isnan(D))
    throw InputError(cubic ? "the cubic model needs --eta D (the noise intensity, in (0, 1])"
                           : "the quintic model needs --sigma D (the noise intensity, in (0, 1])");
  if (!(D > 0 && D <= 1))
    throw InputError(fmt::format("--{} = {} is out of range (0, 1]", cubic ? "eta" : "sigma", D));
  if (!(o.eps >= -1 && o.eps <= 1)) throw InputError(fmt::format("--eps = {} is out of range [-1, 1]", o.eps));

  const stationary::Distribution P(m, o.eps, D);
  if (!o.table.empty()) {
    std::vector<double> r, p;
    P.table(o.points, r, p);
    std::string out = fmt::format("# exact stationary density P_s(|a|), {} model, eps = {}, {} = {}\n",
                                  o.model, o.eps, cubic ? "eta" : "sigma", D);
    out += "r,P_s\n";
    for (std::size_t i = 0; i < r.size(); ++i) out += fmt::format("{:.17g},{:.17g}\n", r[i], p[i]);
    write_text_atomic(o.table, out);
    spdlog::info("wrote {} ({} points)", o.table, o.points);
  }
  if (!o.out.empty()) {
    std::vector<double> r, p;
    P.table(o.points, r, p);
    H5Writer w(o.out);
    write_provenance(w, Provenance::now(0), nullptr);
    w.attr("/", "model", o.model);
    w.attr("/", "eps", o.eps);
    w.attr("/", "D", D);
    w.attr("/", "mode", P.mode());
    w.attr("/", "mean", P.mean());
    w.attr("/", "std", P.stddev());
    w.scale("r", r, "1", "amplitude |a|");
    w.dataset("P_s", p, {"r"}, "1", "exact stationary density of |a| (normalised on r)");
    w.commit();
    spdlog::info("wrote {}", o.out);
  }
  const nlohmann::json j = {{"model", o.model}, {"eps", o.eps},       {"D", D},
                            {"mode", P.mode()}, {"mean", P.mean()}, {"std", P.stddev()}};
  if (o.common.json) emit_json(j);
  else
    fmt::print("{} model, eps = {}, D = {}: mode |a| = {:.12g}, mean = {:.12g}, std = {:.12g}\n", o.model, o.eps,
               D, P.mode(), P.mean(), P.stddev());
}

}  // namespace

void register_continuum_ps(CLI::App& continuum) {
  auto o = std::make_shared<PsOptions>();
  auto* cmd = continuum.add_subcommand(
      "ps", "exact stationary density P_s(|a|) of da/dt = eps a - |a|^(2m) a + sqrt(D) zeta: mode, mean, std");
  add_common_options(cmd, o->common, /*scene=*/false);
  cmd->add_option("--model", o->model, "cubic (m = 1, D = eta) or quintic (m = 2, D = sigma)")
      ->check(CLI::IsMember({"cubic", "quintic"}));
  cmd->add_option("--eps", o->eps, "bifurcation parameter eps, in [-1, 1]")->required();
  cmd->add_option("--eta", o->eta, "cubic noise intensity eta, in (0, 1]");
  cmd->add_option("--sigma", o->sigma, "quintic noise intensity sigma, in (0, 1]");
  cmd->add_option("--table", o->table, "write r and P_s(r) as CSV")->type_name("FILE.csv");
  cmd->add_option("--out", o->out, "write r and P_s(r) as HDF5 (with provenance)")->type_name("FILE.h5");
  cmd->add_option("--points", o->points, "points in the table")->check(CLI::Range(2, 10000000));
  cmd->callback([o] { run_ps(*o); });
}

}  // namespace lf::app
