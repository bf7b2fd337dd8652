#include "granular/energy_series.hpp"

#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"
#include "granular/simulation.hpp"

namespace lf::granular {

void EnergySeries::on_start(const RunInfo& info, const Sample& s) {
  if (!info.resumed) record(s);
}

void EnergySeries::on_sample(const Sample& s) { record(s); }

void EnergySeries::record(const Sample& s) {
  const EnergyBalance e = sim_->energy();  // the Simulation is at s.t during the call
  t.push_back(s.t);
  kinetic.push_back(e.kinetic);
  potential.push_back(e.potential);
  floor_work.push_back(e.floor_work);
  dissipated.push_back(e.dissipated);
  temperature.push_back(sim_->kinetic_temperature());
}

void EnergySeries::write(H5Writer& out, const std::string& group) const {
  out.append_scale(group + "/t", t, "sqrt(d/g)", "time");
  const std::vector<std::string> dims{group + "/t"};
  out.append(group + "/kinetic", kinetic, dims, "m g d", "kinetic energy sum v^2/2");
  out.append(group + "/potential", potential, dims, "m g d", "potential energy sum g z");
  out.append(group + "/floor_work", floor_work, dims, "m g d", "work done by the floor so far");
  out.append(group + "/dissipated", dissipated, dims, "m g d", "energy dissipated so far");
  out.append(group + "/temperature", temperature, dims, "m g d",
             "kinetic temperature (1/3N) sum |v - <v>|^2");
}

void EnergySeries::flush(H5Writer& out, const std::string& group) {
  write(out, group);
  for (auto* v : {&t, &kinetic, &potential, &floor_work, &dissipated, &temperature}) v->clear();
}

// The samples not yet flushed (none when the runner saves right after a flush).
void EnergySeries::save(H5Writer& out, const std::string& group) const {
  out.group(group);
  obs_io::put(out, group, "t", t);
  obs_io::put(out, group, "kinetic", kinetic);
  obs_io::put(out, group, "potential", potential);
  obs_io::put(out, group, "floor_work", floor_work);
  obs_io::put(out, group, "dissipated", dissipated);
  obs_io::put(out, group, "temperature", temperature);
}

void EnergySeries::restore(const H5Reader& in, const std::string& group) {
  t = obs_io::get(in, group, "t");
  kinetic = obs_io::get(in, group, "kinetic");
  potential = obs_io::get(in, group, "potential");
  floor_work = obs_io::get(in, group, "floor_work");
  dissipated = obs_io::get(in, group, "dissipated");
  temperature = obs_io::get(in, group, "temperature");
}

}  // namespace lf::granular
