#pragma once
// The energy series of a run (kinetic, potential, floor work, dissipated) every
// run.energy_dt: the observer `granular run` always attaches; results under /energy,
// appended at each flush() (the vectors then hold the samples since the last flush).
#include <string>
#include <vector>

#include "granular/observer.hpp"

namespace lf::granular {

class Simulation;

class EnergySeries final : public Observer {
 public:
  EnergySeries(const Simulation& sim, double dt) : sim_(&sim), dt_(dt) {}
  std::string name() const override { return "energy"; }
  double sample_interval() const override { return dt_; }
  void on_start(const RunInfo& info, const Sample& s) override;
  void on_sample(const Sample& s) override;
  void write(H5Writer& out, const std::string& group) const override;
  void flush(H5Writer& out, const std::string& group) override;
  void save(H5Writer& out, const std::string& group) const override;
  void restore(const H5Reader& in, const std::string& group) override;

  std::vector<double> t, kinetic, potential, floor_work, dissipated, temperature;

 private:
  void record(const Sample& s);
  const Simulation* sim_;
  double dt_;
};

}  // namespace lf::granular
