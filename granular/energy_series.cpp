#include "granular/energy_series.hpp"

#include "common/h5.hpp"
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
  out.scale(group + "/t", t, "sqrt(d/g)", "time");
  const std::vector<std::string> dims{group + "/t"};
  out.dataset(group + "/kinetic", kinetic, dims, "m g d", "kinetic energy sum v^2/2");
  out.dataset(group + "/potential", potential, dims, "m g d", "potential energy sum g z");
  out.dataset(group + "/floor_work", floor_work, dims, "m g d", "work done by the floor so far");
  out.dataset(group + "/dissipated", dissipated, dims, "m g d", "energy dissipated so far");
  out.dataset(group + "/temperature", temperature, dims, "m g d",
              "kinetic temperature (1/3N) sum |v - <v>|^2");
}

void EnergySeries::save(H5Writer& out, const std::string& group) const { write(out, group); }

void EnergySeries::restore(const H5Reader& in, const std::string& group) {
  t = in.real(group + "/t");
  kinetic = in.real(group + "/kinetic");
  potential = in.real(group + "/potential");
  floor_work = in.real(group + "/floor_work");
  dissipated = in.real(group + "/dissipated");
  temperature = in.real(group + "/temperature");
}

}  // namespace lf::granular
