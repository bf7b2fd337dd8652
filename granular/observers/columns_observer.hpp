#pragma once
// Column series (the paper's Fig. fig:SpatioTemporal and Secs. sec:StaticStructure,
// sec:Amplitude): every observe.column_dt, on columns of width observe.column_dx along x
// (all heights, all y), the number of particles n(x_j, t) in each column and the mean
// vertical velocity v_z(x_j, t) of the particles in it (0 in an empty column). Column
// centres x_j = (j + 1/2) dx. Samples before observe.transient are ignored.
// The series are appended to the run file at each flush() and then dropped from memory:
// times(), counts() and vz() hold the samples since the last flush.
#include <string>
#include <vector>

#include "common/h5.hpp"
#include "common/scene.hpp"
#include "granular/observer.hpp"

namespace lf::granular {

class ColumnsObserver : public Observer {
 public:
  struct Config {
    double column_dt = 0.02;
    double column_dx = 1.0;
    double transient = 10.0;
    // storage of the mean v_z (observe.mean_precision; float64 here keeps unit checks exact)
    H5Store mean_store = H5Store::F64;
    static Config from_scene(const Scene& scene);
  };
  explicit ColumnsObserver(Config c) : cfg_(c) {}

  std::string name() const override { return "columns"; }
  double sample_interval() const override { return cfg_.column_dt; }
  void on_start(const RunInfo& info, const Sample& s) override;
  void on_sample(const Sample& s) override;
  void write(H5Writer& out, const std::string& group) const override;
  void flush(H5Writer& out, const std::string& group) override;
  void save(H5Writer& out, const std::string& group) const override;
  void restore(const H5Reader& in, const std::string& group) override;

  std::size_t nx() const { return nx_; }
  double dx() const { return dx_; }
  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& counts() const { return n_; }  // [t][x]
  const std::vector<double>& vz() const { return vz_; }     // [t][x]

 private:
  Config cfg_;
  std::size_t nx_ = 0;
  double dx_ = 1;
  bool started_ = false;
  std::vector<double> cnt_, svz_;  // scratch of one sample (allocated once)
  std::vector<double> t_, n_, vz_;
};

}  // namespace lf::granular
