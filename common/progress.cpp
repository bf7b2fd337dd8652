#include "common/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace lf {

namespace {
bool g_quiet = false;
}
void set_global_quiet(bool quiet) { g_quiet = quiet; }
bool global_quiet() { return g_quiet; }

Progress::Progress(std::string label, double total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      active_(!quiet && !g_quiet && isatty(fileno(stderr)) && total > 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  const double el = std::chrono::duration<double>(now - start_).count();
  const double f = done / total_;
  const double rate = el > 0 ? done / el : 0;
  const double left = rate > 0 ? (total_ - done) / rate : 0;
  std::fprintf(stderr, "\r%s %5.1f%%  %.3g/s  %.0f s left   ", label_.c_str(), 100 * f, rate, left);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!active_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  active_ = false;
}

}  // namespace lf
