#pragma once
// Centre-of-mass height and kinetic energy every observe.sample_dt, from t = 0 (the
// low-frequency oscillations of Sec. sec:ConvectionTransient are read off z_cm(t)):
// z_cm (lab frame), z_cm - z_f (above the floor), kinetic energy sum |v|^2 / 2 (m = 1).
// Appended to the run file at each flush(); the accessors hold the samples since then.
#include <string>
#include <vector>

#include "common/scene.hpp"
#include "granular/observer.hpp"

namespace lf::granular {

class CentreOfMassObserver : public Observer {
 public:
  explicit CentreOfMassObserver(double sample_dt) : dt_(sample_dt) {}
  static double interval_from_scene(const Scene& s) { return s.real("observe.sample_dt"); }

  std::string name() const override { return "com"; }
  double sample_interval() const override { return dt_; }
  void on_start(const RunInfo& info, const Sample& s) override;
  void on_sample(const Sample& s) override;
  void write(H5Writer& out, const std::string& group) const override;
  void flush(H5Writer& out, const std::string& group) override;
  void save(H5Writer& out, const std::string& group) const override;
  void restore(const H5Reader& in, const std::string& group) override;

  const std::vector<double>& times() const { return t_; }
  const std::vector<double>& z_cm() const { return z_; }
  const std::vector<double>& z_cm_floor() const { return zf_; }
  const std::vector<double>& kinetic() const { return ek_; }

 private:
  void record(const Sample& s);
  double dt_;
  bool restored_ = false;
  std::vector<double> t_, z_, zf_, ek_;
};

}  // namespace lf::granular
