#include "granular/observers/centre_of_mass_observer.hpp"

#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"

namespace lf::granular {

void CentreOfMassObserver::on_start(const RunInfo& /*info*/, const Sample& s) {
  if (restored_) return;  // a resumed run already holds the sample at its start time
  record(s);
}

void CentreOfMassObserver::on_sample(const Sample& s) { record(s); }

void CentreOfMassObserver::record(const Sample& s) {
  if (s.n == 0) return;
  double zs = 0, ek = 0;
  for (std::size_t k = 0; k < s.n; ++k) {
    zs += s.z[k];
    ek += s.vx[k] * s.vx[k] + s.vy[k] * s.vy[k] + s.vz[k] * s.vz[k];
  }
  const double zcm = zs / static_cast<double>(s.n);
  t_.push_back(s.t);
  z_.push_back(zcm);
  zf_.push_back(zcm - s.floor_z);
  ek_.push_back(0.5 * ek);
}

void CentreOfMassObserver::write(H5Writer& out, const std::string& g) const {
  out.group(g);
  out.append_scale(g + "/t", t_, "sqrt(d/g)", "sample time");
  out.append(g + "/z_cm", z_, {"t"}, "d", "centre-of-mass height (lab frame)");
  out.append(g + "/z_cm_floor", zf_, {"t"}, "d", "centre-of-mass height above the floor");
  out.append(g + "/kinetic", ek_, {"t"}, "m g d", "total kinetic energy sum |v|^2 / 2");
  out.attr(g, "sample_dt", dt_);
}

void CentreOfMassObserver::flush(H5Writer& out, const std::string& g) {
  write(out, g);
  for (auto* v : {&t_, &z_, &zf_, &ek_}) v->clear();
}

void CentreOfMassObserver::save(H5Writer& out, const std::string& g) const {
  out.group(g);
  obs_io::put(out, g, "t", t_);
  obs_io::put(out, g, "z", z_);
  obs_io::put(out, g, "zf", zf_);
  obs_io::put(out, g, "ek", ek_);
}

void CentreOfMassObserver::restore(const H5Reader& in, const std::string& g) {
  t_ = obs_io::get(in, g, "t");
  z_ = obs_io::get(in, g, "z");
  zf_ = obs_io::get(in, g, "zf");
  ek_ = obs_io::get(in, g, "ek");
  restored_ = true;
}

}  // namespace lf::granular
