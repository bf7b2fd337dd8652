#pragma once
// Geometry of the box and parameters of the drive: fixed for the whole run.
// Units: sphere diameter d = 1, mass m = 1, gravity g = 1 (time sqrt(d/g)).
#include <cstdint>
#include <limits>

namespace lf::granular {

enum class XBoundary : std::uint8_t { Periodic, Elastic, Dissipative };  // pbc, ebc, dbc
enum class DriveKind : std::uint8_t { BiParabolic, Sine, None };

struct Box {
  double lx = 50, ly = 5;
  // Height of the periodic box for z_periodic; +infinity for the open-top vibrated box.
  double lz = std::numeric_limits<double>::infinity();
  XBoundary x_boundary = XBoundary::Elastic;
  bool y_periodic = false;  // false: elastic y walls at y = 0 and y = ly
  bool z_periodic = false;  // false: floor below, open top (the vibrated bed)
  double wall_restitution = 0.9;  // x walls with dbc
  bool has_floor() const { return !z_periodic; }
};

// The floor (and the whole box with it) moves as z_f(t); see drive.hpp for the shapes.
struct DriveParams {
  DriveKind kind = DriveKind::BiParabolic;
  double amplitude = 0.1;  // A, in d
  double omega = 33.0;     // angular frequency, in sqrt(g/d); period T = 2 pi / omega
};

}  // namespace lf::granular
