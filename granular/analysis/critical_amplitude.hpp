#pragma once
// The amplitude of the critical mode (Sec. sec:Amplitude). The paper's definition:
//   "A_c is the amplitude of the mode k_c in v_z(x,t)/omega, with k_c determined by the
//    structure factor maximum. The final value of <A_c>_t is obtained by averaging over
//    the whole simulation time."
// With the normalisation of its ansatz eq. eq:solution, w = (a/sqrt3) e^(i k_c x) + c.c.,
//   v^(k, t) = (1/N_x) sum_j v(x_j, t) e^(-2 pi i k x_j),   A(k, t) = sqrt(3) |v^(k, t)| / omega,
// on the columns x_j = (j + 1/2) dx, so that a pattern omega [(a/sqrt3) e^(2 pi i k x) + c.c.]
// gives A = |a|, the amplitude the cubic and quintic equations and the fits speak of.
//
// Two quantities share that projection and must not be confused:
//  * A_c, the paper's: the mode of v_z(x, t) itself, time mean kept. With walls the rolls
//    stay in place, so the convective pattern *is* the time mean; removing it removes the
//    pattern whose amplitude is wanted.
//  * A_w, the fluctuation amplitude: the same mode of w = v_z - <v_z>_t, the field the
//    stochastic Swift-Hohenberg equation eq. eq:normalform describes ("the fluctuating
//    vertical velocity w(z,t) = v_z(x,t) - <v_z(x,t)>_t").
// Which v_z(x, t) is meant the paper does not say beyond "the vertical velocity field";
// VelocityField names the readings the analysis offers (docs/observables.md compares them).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace lf::granular::analysis {

enum class TimeMean { Keep, Subtract };

// field: [t][x] on n_x columns of width dx, samples t in [t0, t1). Throws
// std::invalid_argument on a bad range or omega <= 0.
std::vector<double> mode_amplitude(std::span<const double> field, std::size_t nx, double dx, std::size_t t0,
                                   std::size_t t1, double k, double omega, TimeMean mean);

// The readings of "the vertical velocity field v_z(x, t)":
//  * column_mean: mean v_z of the particles in each d-wide column, all heights (columns/vz);
//  * flux: the column's vertical particle flux n(x, t) v_z(x, t) divided by the mean column
//    count N / N_x, so that it is a velocity and a uniform bed gives the column mean back;
//  * height: v_z on the short-time field grid at the one height where the time-averaged C
//    peaks (fields/window_vz; the windows' time resolution).
enum class VelocityField { ColumnMean, Flux, Height };
VelocityField velocity_field_from_name(const std::string& name);  // throws std::invalid_argument
std::string name_of(VelocityField f);

// The flux reading from the column series: n[t][x] v_z[t][x] * N_x / N.
std::vector<double> column_flux(std::span<const double> n, std::span<const double> vz, std::size_t nx,
                                double n_particles);

}  // namespace lf::granular::analysis
