#include "common/summary_columns.hpp"

namespace lf {

const std::vector<SummaryColumn>& sweep_summary_columns() {
  using T = SummaryColumn::Type;
  static const std::vector<SummaryColumn> cols{
      {"omega", T::Real, "sqrt(g/d)", "angular drive frequency"},
      {"eps", T::Real, "1", "(omega - omega_c) / omega_c, omega_c of the point's branch (transition.csv: eps_from)"},
      {"boundary", T::Text, "", "x boundary of the point (pbc, ebc, dbc)"},
      {"branch", T::Text, "",
       "the point's branch: its boundary, then each sweep axis as key=value (one omega_c per branch)"},
      {"seed", T::Integer, "1", "run.seed of the point"},
      {"seed_index", T::Integer, "1", "index of the seed among the point's seeds"},
      {"amplitude", T::Real, "d", "drive amplitude A"},
      {"lx", T::Real, "d", "box length l_x"},
      {"C_mean", T::Real, "sqrt(g d)", "C of the time-averaged field <v_z(x, z)>_t"},
      {"C_err", T::Real, "sqrt(g d)", "error of C_mean (blocks)"},
      {"C_star", T::Real, "1", "C_mean / (A omega)"},
      {"C_star_err", T::Real, "1", "error of C_star"},
      {"C_t_mean", T::Real, "sqrt(g d)", "time average of C(t) of the short-time fields"},
      {"C_t_err", T::Real, "sqrt(g d)", "error of C_t_mean (blocks of windows)"},
      {"C_t_star", T::Real, "1", "C_t_mean / (A omega)"},
      {"C_t_star_err", T::Real, "1", "error of C_t_star"},
      {"tau_v", T::Real, "sqrt(d/g)", "decay time of the velocity self-correlation F_v"},
      {"tau_v_err", T::Real, "sqrt(d/g)", "error of tau_v (blocks)"},
      {"tau_v_resolved", T::Integer, "1", "1 when the fitted tail falls by 1/e inside the fit window"},
      {"k_c", T::Real, "1/d", "position of the maximum of S(k) (continuous k)"},
      {"k_c_err", T::Real, "1/d", "error of k_c (blocks)"},
      {"k_c_edge", T::Integer, "1",
       "1 when the maximum of S(k) is the lowest k searched (k_min): S(k) rises towards long waves, no interior peak"},
      {"S_m", T::Real, "1", "S(k_c), the structure factor maximum"},
      {"S_m_err", T::Real, "1", "error of S_m (blocks)"},
      {"A_c_mean", T::Real, "1", "<A_c>_t, mode k_c of v_z(x, t)/omega, time mean kept (the analysis's reading)"},
      {"A_c_err", T::Real, "1", "error of A_c_mean (blocking)"},
      {"A_c_std", T::Real, "1", "standard deviation of A_c(t)"},
      {"A_c_tau", T::Real, "sqrt(d/g)", "integrated autocorrelation time of A_c(t)"},
      {"A_col_mean", T::Real, "1", "<A_c>_t from the column-mean v_z(x, t)"},
      {"A_flux_mean", T::Real, "1", "<A_c>_t from the column flux n v_z / (N / N_x)"},
      {"A_height_mean", T::Real, "1", "<A_c>_t from the short-time v_z at the height of C"},
      {"A_lx_mean", T::Real, "1", "<A>_t of the wall-compatible mode k = 1/l_x (column-mean v_z)"},
      {"A_w_mean", T::Real, "1", "<A_w>_t, mode k_c of w = v_z - <v_z>_t (the Swift-Hohenberg field)"},
      {"A_w_err", T::Real, "1", "error of A_w_mean (blocking)"},
      {"lfo_frequency", T::Real, "sqrt(g/d)/(2 pi)", "low-frequency oscillation of z_cm (NaN: no peak)"},
      {"t", T::Real, "sqrt(d/g)", "simulated time of the run"},
      {"wall_seconds", T::Real, "s", "wall time of the point's run"},
      {"events", T::Integer, "1", "events processed"},
  };
  return cols;
}

const SummaryColumn* find_summary_column(const std::string& name) {
  for (const auto& c : sweep_summary_columns())
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace lf
