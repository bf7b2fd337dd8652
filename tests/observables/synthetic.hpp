#pragma once
// Synthetic particle configurations for the observer tests: a Sample owning its arrays.
#include <vector>

#include "granular/box.hpp"
#include "granular/observer.hpp"

namespace lf::granular::test {

struct OwnedSample {
  std::vector<double> x, y, z, vx, vy, vz;
  Box box;
  DriveParams drive;
  double t = 0, floor_z = 0;
  void add(double px, double py, double pz, double ux, double uy, double uz) {
    x.push_back(px); y.push_back(py); z.push_back(pz);
    vx.push_back(ux); vy.push_back(uy); vz.push_back(uz);
  }
  void clear() { for (auto* v : {&x, &y, &z, &vx, &vy, &vz}) v->clear(); }
  Sample view() const {
    Sample s;
    s.t = t;
    s.n = x.size();
    s.x = x; s.y = y; s.z = z; s.vx = vx; s.vy = vy; s.vz = vz;
    s.floor_z = floor_z;
    s.box = &box;
    s.drive = &drive;
    return s;
  }
  RunInfo info() const {
    RunInfo i;
    i.n_particles = x.size();
    i.box = box;
    i.drive = drive;
    return i;
  }
};

}  // namespace lf::granular::test
