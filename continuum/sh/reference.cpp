#include "continuum/sh/reference.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <cstring>

#include <fmt/format.h>

#include "common/error.hpp"
#include "continuum/sh/semilinear.hpp"

namespace lf::sh {

namespace {

struct Data {
  Semilinear* p;
  std::vector<cplx> w, f;
};

int rhs(realtype, N_Vector y, N_Vector ydot, void* ud) {
  auto* d = static_cast<Data*>(ud);
  Spectral& s = d->p->spectral();
  s.forward(N_VGetArrayPointer(y), d->w.data());
  d->p->rhs(d->w.data(), d->f.data());
  s.backward(d->f.data(), N_VGetArrayPointer(ydot));
  return 0;
}

int psetup(realtype, N_Vector, N_Vector, booleantype, booleantype* jcur, realtype, void*) {
  *jcur = SUNFALSE;  // nothing stored: the preconditioner depends on gamma only
  return 0;
}

// z = (I - gamma L)^-1 r, exact for the diagonal linear part.
int psolve(realtype, N_Vector, N_Vector, N_Vector r, N_Vector z, realtype gamma, realtype, int,
           void* ud) {
  auto* d = static_cast<Data*>(ud);
  Spectral& s = d->p->spectral();
  s.forward(N_VGetArrayPointer(r), d->w.data());
  const auto& lam = d->p->lambda();
  for (std::size_t m = 0; m < d->w.size(); ++m) d->w[m] /= (1.0 - gamma * lam[m]);
  s.backward(d->w.data(), N_VGetArrayPointer(z));
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw RunError(fmt::format("SUNDIALS reference: {} failed (flag {})", what, flag));
}

}  // namespace

std::vector<double> reference_solve(const Model& model, const Grid& grid, Dealias dealias,
                                    const std::vector<double>& w0, double T,
                                    const ReferenceOptions& o, ReferenceStats* stats) {
  if (w0.size() != grid.N) throw InputError("reference_solve: w0 has the wrong length");
  Semilinear p(model, grid, dealias, Planner::Estimate);
  Data d{&p, std::vector<cplx>(p.modes()), std::vector<cplx>(p.modes())};

  SUNContext ctx = nullptr;
  check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
  const auto n = static_cast<sunindextype>(grid.N);
  N_Vector y = N_VNew_Serial(n, ctx);
  std::memcpy(N_VGetArrayPointer(y), w0.data(), sizeof(double) * grid.N);
  void* mem = CVodeCreate(CV_BDF, ctx);
  SUNLinearSolver ls = SUNLinSol_SPGMR(y, SUN_PREC_LEFT, 30, ctx);
  std::vector<double> out(grid.N);
  int flag = 0;
  try {
    check(CVodeInit(mem, rhs, 0.0, y), "CVodeInit");
    check(CVodeSetUserData(mem, &d), "CVodeSetUserData");
    check(CVodeSStolerances(mem, o.rtol, o.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem, o.max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetLinearSolver(mem, ls, nullptr), "CVodeSetLinearSolver");
    check(CVodeSetPreconditioner(mem, psetup, psolve), "CVodeSetPreconditioner");
    check(CVodeSetStopTime(mem, T), "CVodeSetStopTime");
    realtype t = 0.0;
    flag = CVode(mem, T, y, &t, CV_NORMAL);
    check(flag, "CVode");
    std::memcpy(out.data(), N_VGetArrayPointer(y), sizeof(double) * grid.N);
    if (stats) {
      long v = 0;
      CVodeGetNumSteps(mem, &v);
      stats->steps = v;
      CVodeGetNumRhsEvals(mem, &v);
      stats->rhs_evals = v;
      CVodeGetNumLinIters(mem, &v);
      stats->lin_iters = v;
    }
  } catch (...) {
    CVodeFree(&mem);
    SUNLinSolFree(ls);
    N_VDestroy(y);
    SUNContext_Free(&ctx);
    throw;
  }
  CVodeFree(&mem);
  SUNLinSolFree(ls);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
  return out;
}

}  // namespace lf::sh
