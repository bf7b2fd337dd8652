// The program's one FFTW planner lock and its real transform pair (fft.hpp).
#include "common/fft.hpp"

#include <fftw3.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "common/error.hpp"

namespace lf {

FftPlanner fft_planner_from_name(const std::string& s) {
  if (s == "estimate") return FftPlanner::Estimate;
  if (s == "measure") return FftPlanner::Measure;
  throw InputError("fft planner: unknown '" + s + "' (allowed: estimate, measure)");
}

std::filesystem::path fftw_wisdom_path() {
  if (const char* p = std::getenv("LF_FFTW_WISDOM"); p && *p) return p;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
    return std::filesystem::path(x) / "leidenfrost" / "fftw-wisdom";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".cache" / "leidenfrost" / "fftw-wisdom";
  return {};
}

std::mutex& fft_planner_mutex() {
  static std::mutex m;
  return m;
}

namespace {
bool g_wisdom_loaded = false;  // under fft_planner_mutex

void load_wisdom_once() {
  if (g_wisdom_loaded) return;
  g_wisdom_loaded = true;
  const auto p = fftw_wisdom_path();
  if (!p.empty() && std::filesystem::exists(p)) {
    if (!fftw_import_wisdom_from_filename(p.c_str()))
      spdlog::warn("FFTW wisdom file {} unreadable; planning afresh", p.string());
  }
}

void save_wisdom() {
  const auto p = fftw_wisdom_path();
  if (p.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(p.parent_path(), ec);
  // a temporary name, then a rename: a concurrent run never reads half a file
  const auto tmp = p.string() + ".tmp" + std::to_string(reinterpret_cast<std::uintptr_t>(&ec));
  if (fftw_export_wisdom_to_filename(tmp.c_str())) std::filesystem::rename(tmp, p, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}
}  // namespace

RealFft::RealFft(std::size_t n, FftPlanner planner) : n_(n) {
  if (n == 0 || n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("RealFft: length " + std::to_string(n) + " out of range");
  std::lock_guard lock(fft_planner_mutex());
  real_ = static_cast<double*>(fftw_malloc(sizeof(double) * n));
  spec_ = reinterpret_cast<std::complex<double>*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)));
  if (!real_ || !spec_) {
    fftw_free(real_);
    fftw_free(spec_);
    throw RunError("FFTW: out of memory for a transform of length " + std::to_string(n));
  }
  const unsigned flags = planner == FftPlanner::Measure ? FFTW_MEASURE : FFTW_ESTIMATE;
  if (planner == FftPlanner::Measure) load_wisdom_once();
  const int ni = static_cast<int>(n);
  auto* spec = reinterpret_cast<fftw_complex*>(spec_);
  fwd_ = fftw_plan_dft_r2c_1d(ni, real_, spec, flags);
  bwd_ = fftw_plan_dft_c2r_1d(ni, spec, real_, flags);
  if (!fwd_ || !bwd_) {
    if (fwd_) fftw_destroy_plan(static_cast<fftw_plan>(fwd_));
    if (bwd_) fftw_destroy_plan(static_cast<fftw_plan>(bwd_));
    fftw_free(real_);
    fftw_free(spec_);
    throw RunError("FFTW: planning failed for a transform of length " + std::to_string(n));
  }
  if (planner == FftPlanner::Measure) save_wisdom();
  // FFTW_MEASURE overwrites the arrays while it times
  std::memset(real_, 0, sizeof(double) * n);
  std::memset(static_cast<void*>(spec_), 0, sizeof(fftw_complex) * (n / 2 + 1));
}

RealFft::~RealFft() {
  std::lock_guard lock(fft_planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(fwd_));
  fftw_destroy_plan(static_cast<fftw_plan>(bwd_));
  fftw_free(real_);
  fftw_free(spec_);
}

void RealFft::forward() { fftw_execute(static_cast<fftw_plan>(fwd_)); }
void RealFft::backward() { fftw_execute(static_cast<fftw_plan>(bwd_)); }

}  // namespace lf
