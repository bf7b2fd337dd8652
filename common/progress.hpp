#pragma once
// One progress line on stderr (fraction, rate, time left), redrawn at most 4 times a
// second, and only when stderr is a terminal and not --quiet. Cheap to call in a loop.
#include <chrono>
#include <string>

namespace lf {

class Progress {
 public:
  Progress(std::string label, double total, bool quiet = false);
  ~Progress();
  void update(double done);  // done in the same units as total (time units, steps, points)
  void finish();

 private:
  std::string label_;
  double total_;
  bool active_;
  std::chrono::steady_clock::time_point start_, last_;
};

// Set by main() from --quiet; Progress objects consult it too.
void set_global_quiet(bool quiet);
bool global_quiet();

}  // namespace lf
