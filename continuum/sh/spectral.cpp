#include "continuum/sh/spectral.hpp"

#include <fftw3.h>

#include <cstdlib>
#include <cstring>
#include <mutex>

#include <spdlog/spdlog.h>

#include "common/error.hpp"

namespace lf::sh {

Planner planner_from_name(const std::string& s) {
  if (s == "estimate") return Planner::Estimate;
  if (s == "measure") return Planner::Measure;
  throw InputError("fft planner: unknown '" + s + "' (allowed: estimate, measure)");
}

std::filesystem::path wisdom_path() {
  if (const char* p = std::getenv("LF_FFTW_WISDOM"); p && *p) return p;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "leidenfrost" / "fftw-wisdom";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "leidenfrost" / "fftw-wisdom";
  return {};
}

namespace {
std::mutex g_plan_mutex;  // the FFTW planner is not thread-safe
bool g_wisdom_loaded = false;

void load_wisdom_once() {
  if (g_wisdom_loaded) return;
  g_wisdom_loaded = true;
  const auto p = wisdom_path();
  if (!p.empty() && std::filesystem::exists(p)) {
    if (!fftw_import_wisdom_from_filename(p.c_str()))
      spdlog::warn("FFTW wisdom file {} unreadable; planning afresh", p.string());
  }
}

void save_wisdom() {
  const auto p = wisdom_path();
  if (p.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(p.parent_path(), ec);
  // Write to a temporary name, then rename: concurrent runs never see half a file.
  const auto tmp = p.string() + ".tmp" + std::to_string(reinterpret_cast<std::uintptr_t>(&ec));
  if (fftw_export_wisdom_to_filename(tmp.c_str())) std::filesystem::rename(tmp, p, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}
}  // namespace

Spectral::Spectral(std::size_t n, Planner planner) : n_(n) {
  if (n < 4 || n % 2 != 0) throw InputError("grid.N must be even and >= 4 (got " + std::to_string(n) + ")");
  std::lock_guard<std::mutex> lock(g_plan_mutex);
  real_ = static_cast<double*>(fftw_malloc(sizeof(double) * n));
  spec_ = reinterpret_cast<cplx*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)));
  if (!real_ || !spec_) throw RunError("FFTW: out of memory for N = " + std::to_string(n));
  unsigned flags = planner == Planner::Measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  if (planner == Planner::Measure) load_wisdom_once();
  const int ni = static_cast<int>(n);
  fwd_ = fftw_plan_dft_r2c_1d(ni, real_, reinterpret_cast<fftw_complex*>(spec_), flags);
  bwd_ = fftw_plan_dft_c2r_1d(ni, reinterpret_cast<fftw_complex*>(spec_), real_, flags);
  if (!fwd_ || !bwd_) throw RunError("FFTW: planning failed for N = " + std::to_string(n));
  if (planner == Planner::Measure) save_wisdom();
  std::memset(real_, 0, sizeof(double) * n);
  std::memset(static_cast<void*>(spec_), 0, sizeof(cplx) * (n / 2 + 1));
}

Spectral::~Spectral() {
  std::lock_guard<std::mutex> lock(g_plan_mutex);
  if (fwd_) fftw_destroy_plan(static_cast<fftw_plan>(fwd_));
  if (bwd_) fftw_destroy_plan(static_cast<fftw_plan>(bwd_));
  fftw_free(real_);
  fftw_free(spec_);
}

void Spectral::forward() {
  fftw_execute(static_cast<fftw_plan>(fwd_));
  const double s = 1.0 / static_cast<double>(n_);
  const std::size_t m = modes();
  for (std::size_t i = 0; i < m; ++i) spec_[i] *= s;
}

void Spectral::forward_unscaled() { fftw_execute(static_cast<fftw_plan>(fwd_)); }

void Spectral::backward() { fftw_execute(static_cast<fftw_plan>(bwd_)); }

void Spectral::forward(const double* in, cplx* out) {
  std::memcpy(real_, in, sizeof(double) * n_);
  forward();
  std::memcpy(static_cast<void*>(out), spec_, sizeof(cplx) * modes());
}

void Spectral::backward(const cplx* in, double* out) {
  std::memcpy(static_cast<void*>(spec_), in, sizeof(cplx) * modes());
  backward();
  std::memcpy(out, real_, sizeof(double) * n_);
}

}  // namespace lf::sh
