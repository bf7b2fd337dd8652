#pragma once
// A model put on a grid: the diagonal linear operator lambda_m = lambda(k_m), the
// dealiasing mask, and the pseudo-spectral nonlinear term
//   N^_m = mask_m * FFT[ N( IFFT[w^] ) ]_m.
// Built once per run (tables, FFTW plans, buffers); the evaluations allocate nothing.
// This is what every scheme works on, whatever the model.
#include <memory>
#include <vector>

#include "continuum/sh/grid.hpp"
#include "continuum/sh/model.hpp"
#include "continuum/sh/spectral.hpp"

namespace lf::sh {

class Semilinear {
 public:
  Semilinear(const Model& model, const Grid& grid, Dealias dealias, Planner planner);

  const Model& model() const { return model_; }
  const Grid& grid() const { return grid_; }
  Dealias dealias() const { return dealias_; }
  std::size_t modes() const { return lambda_.size(); }
  const std::vector<double>& lambda() const { return lambda_; }
  const std::vector<double>& mask() const { return mask_; }
  // mask_m / N: what the unscaled transform of nonlinear_stage() must be multiplied by.
  const std::vector<double>& mask_over_n() const { return mask_over_n_; }
  double max_abs_lambda() const { return max_abs_lambda_; }
  Spectral& spectral() { return spectral_; }

  // out = masked FFT of N(IFFT(in)). in and out may alias.
  void nonlinear(const cplx* in, cplx* out);
  // out = lambda * in + nonlinear(in). in and out must not alias.
  void rhs(const cplx* in, cplx* out);

  // The same evaluation without the copies and the mask pass, for schemes that fuse them
  // into their own stage loops (ETD1, ETDRK4): the caller writes the stage vector straight
  // into stage() (FFTW's input buffer), and after nonlinear_stage() reads there
  //   stage()_m = N * FFT[ N( IFFT[stage] ) ]_m   (unscaled, unmasked),
  // so that mask_over_n()_m * stage()_m is nonlinear()'s output; schemes fold that factor
  // into their coefficient tables. Saves a memcpy and a pass over the spectrum per
  // evaluation, which at N ~ 512 is not small next to the two FFTs.
  cplx* stage() { return spectral_.spec(); }
  void nonlinear_stage();

 private:
  const Model& model_;
  Grid grid_;
  Dealias dealias_;
  Spectral spectral_;
  std::vector<double> lambda_, mask_, mask_over_n_;
  double max_abs_lambda_ = 0.0;
};

}  // namespace lf::sh
