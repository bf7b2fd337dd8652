// `leidenfrost granular analyze RUN.h5 [--json] [--out FILE]`: the paper's observables
// from one run file (granular/analysis/run_analysis.hpp); writes RUN.analysis.h5 beside it.
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "granular/analysis/run_analysis.hpp"

namespace lf::app {

namespace {

struct AnalyzeOptions {
  CommonOptions common;
  std::string run_file;
  std::string out;
  granular::analysis::AnalysisOptions a;
  std::string velocity_field = "column_mean";
};

std::string num(const nlohmann::json& j, const char* k) {
  if (!j.contains(k) || j[k].is_null()) return "n/a";
  return fmt::format("{:.6g}", j[k].get<double>());
}

void analyze(const AnalyzeOptions& o) {
  if (!(o.a.min_occupancy >= 0)) throw InputError("--min-occupancy must be >= 0");
  if (!(o.a.fit_lo > 0 && o.a.fit_lo < o.a.fit_hi && o.a.fit_hi <= 1))
    throw InputError(fmt::format("--fit-window {} {}: need 0 < lo < hi <= 1", o.a.fit_lo, o.a.fit_hi));
  if (!(o.a.tail_excess >= 0 && o.a.tail_excess <= 10)) throw InputError("--fit-tail-excess must be in [0, 10]");
  if (!(o.a.noise_sigmas >= 0 && o.a.noise_sigmas <= 100)) throw InputError("--fit-noise-sigmas must be in [0, 100]");
  if (o.a.blocks < 1 || o.a.blocks > 1000) throw InputError("--blocks must be in [1, 1000]");
  if (o.a.hist_bins < 1 || o.a.hist_bins > 100000) throw InputError("--hist-bins must be in [1, 100000]");
  if (!(o.a.c_window_periods >= 0 && o.a.c_window_periods <= 1e6))
    throw InputError(fmt::format("--c-window-periods = {} must be in [0, 1e6]", o.a.c_window_periods));
  auto a = o.a;
  try {
    a.velocity_field = granular::analysis::velocity_field_from_name(o.velocity_field);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--velocity-field: {}", e.what()));
  }
  const std::filesystem::path in(o.run_file);
  const auto r = granular::analysis::analyze_run(in, a);
  const std::filesystem::path out = o.out.empty() ? granular::analysis::analysis_path_for(in) : std::filesystem::path(o.out);
  granular::analysis::write_analysis(r, out);
  nlohmann::json j = r.summary;
  j["analysis_file"] = out.string();
  spdlog::info("granular analyze: wrote {}", out.string());
  if (o.common.json) {
    emit_json(j);
  } else {
    fmt::print("C (time-averaged field) = {} +- {}   C* = {} +- {}\n", num(j, "C_mean"), num(j, "C_err"),
               num(j, "C_star"), num(j, "C_star_err"));
    fmt::print("<C(t)>_t (short-time fields) = {} +- {}   C_t* = {} +- {}\n", num(j, "C_t_mean"), num(j, "C_t_err"),
               num(j, "C_t_star"), num(j, "C_t_star_err"));
    fmt::print("tau_v = {} +- {} (fit window {} .. {}, floor {})\n", num(j, "tau_v"), num(j, "tau_v_err"),
               j["tau_v_fit_window"][0].is_null() ? "n/a" : fmt::format("{:.4g}", j["tau_v_fit_window"][0].get<double>()),
               j["tau_v_fit_window"][1].is_null() ? "n/a" : fmt::format("{:.4g}", j["tau_v_fit_window"][1].get<double>()),
               num(j, "tau_v_floor"));
    fmt::print("k_c = {} +- {}   lambda_c = {}   S_m = {} +- {}\n", num(j, "k_c"), num(j, "k_c_err"),
               num(j, "lambda_c"), num(j, "S_m"), num(j, "S_m_err"));
    fmt::print("<A_c> = {} +- {}   std A_c = {}   (v_z reading: {})\n", num(j, "A_c_mean"), num(j, "A_c_err"),
               num(j, "A_c_std"), j.value("velocity_field", std::string("?")));
    fmt::print("<A_c> by reading: column mean {}, flux {}, height {};  mode 1/l_x {};  <A_w> {}\n",
               num(j, "A_col_mean"), num(j, "A_flux_mean"), num(j, "A_height_mean"), num(j, "A_lx_mean"),
               num(j, "A_w_mean"));
    fmt::print("LFO frequency = {} (omega_LFO = {})\n", num(j, "lfo_frequency"), num(j, "lfo_omega"));
  }
}

}  // namespace

void register_granular_analyze(CLI::App& granular) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* cmd = granular.add_subcommand("analyze", "the paper's observables from a run file");
  cmd->add_option("run", o->run_file, "run file written by `granular run` (RUN.h5)")->required()->type_name("RUN.h5");
  cmd->add_option("--out", o->out, "analysis file (default: RUN.analysis.h5 beside the run)")->type_name("FILE");
  cmd->add_option("--min-occupancy", o->a.min_occupancy,
                  "bins used by C and F_v: mean particles per bin and sample >= this (default 0.1)");
  cmd->add_option("--fit-hi", o->a.fit_hi, "tau_v fit window starts where F_v first drops below this (0.5)");
  cmd->add_option("--fit-lo", o->a.fit_lo,
                  "tau_v fit window ends before F_v first drops below this, or below its noise floor (0.005)");
  cmd->add_option("--fit-tail-excess", o->a.tail_excess,
                  "tau_v fit window skips the quick initial decay: lags where F_v exceeds the fitted tail by this fraction (0.1)");
  cmd->add_option("--fit-noise-sigmas", o->a.noise_sigmas,
                  "tau_v noise floor: this many rms of F_v over its upper half of lags (3; 0: none)");
  cmd->add_option("--blocks", o->a.blocks, "blocks for the errors of C, tau_v, k_c, S_m (5)");
  cmd->add_option("--k-max", o->a.k_max, "k_c is searched in 0 < k <= k_max (0.1; 0: every mode)");
  cmd->add_option("--k-min", o->a.k_min, "k_c is searched from k_min (0: 1/(4 l_x))");
  cmd->add_option("--hist-bins", o->a.hist_bins, "bins of the A_c histogram (40)");
  cmd->add_option("--c-window-periods", o->a.c_window_periods,
                  "C(t) on short-time fields of this many drive periods, the stored windows merged (5, as the "
                  "paper's Fig. fig:FluctuatingConvection)");
  cmd->add_option("--velocity-field", o->velocity_field,
                  "which v_z(x, t) A_c reads: column_mean (default), flux or height (docs/observables.md)");
  add_common_options(cmd, o->common, false);
  cmd->callback([o] { analyze(*o); });
}

}  // namespace lf::app
