#pragma once
// Reading what a figure draws straight from a granular run file (RUN.h5, granular/runner.hpp):
// the time-averaged fields and a stretch of the column series. The one place besides the
// analysis that knows these datasets' layout.
#include <filesystem>
#include <string>
#include <vector>

namespace lf::granular::analysis {

// <n(x,z)>_t, <T(x,z)>_t and <v(x,z)>_t on the run's (x, z) bins (row-major, z slowest).
struct MeanFields {
  std::vector<double> x, z;         // bin centres
  std::vector<double> n, T, vx, vz;  // nz x nx
  double omega = 0, amplitude = 0, lx = 0;
  std::string boundary;
};
// Throws InputError naming the file and the dataset it lacks, or a shape that does not fit.
MeanFields read_mean_fields(const std::filesystem::path& run_file);

// n(x,t) of the columns over the last `span` time units, every `stride`-th sample so that at
// most `max_times` rows are kept.
struct ColumnStretch {
  std::vector<double> x, t;
  std::vector<double> n;  // nt x nx
  double omega = 0, lx = 0;
  std::string boundary;
};
ColumnStretch read_column_stretch(const std::filesystem::path& run_file, double span, std::size_t max_times);

}  // namespace lf::granular::analysis
