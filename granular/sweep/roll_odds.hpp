#pragma once
// Where the runs are bistable (transition.hpp's StateBand), each run is a yes/no outcome:
// rolls or none. The probability of rolls against omega is then the transition's profile,
// and its midpoint a critical frequency with an error:
//   P(rolls | omega) = 1 / (1 + exp(-(omega - omega_half) / width)),
// fitted by maximum likelihood over the runs (GSL's BFGS on the Bernoulli log-likelihood;
// errors from the inverse Fisher information, by the delta method). P goes from 27 % to 73 %
// over omega_half -+ width.
// This is the project's estimator, not the paper's: the paper's omega_c is the average of
// two line intersections of <C>_t(omega) (Sec. sec:ConvectionIntensity), which bistable runs
// do not provide (transition.hpp). Unlike the band's centre, which rests on its two extreme
// runs, omega_half uses every run, and it does not drift outwards as more seeds are run.
// The fit exists only when the states overlap in omega (a bistable band, lo < hi): separated
// states make the likelihood climb as width -> 0, and ok is then false.
#include <span>

namespace lf::granular::sweep {

struct RollOdds {
  bool ok = false;
  double omega_half = 0, omega_half_err = 0;  // NaN unless ok
  double width = 0, width_err = 0;
  int runs = 0, with_rolls = 0;
};

// omega of each run and whether it had rolls (1) or not (0); any order, seeds apart.
RollOdds roll_odds(std::span<const double> omega, std::span<const int> rolls);

}  // namespace lf::granular::sweep
