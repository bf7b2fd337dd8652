#pragma once
// The box's boundary along one axis, as one object (after DynamO's locals): when a sphere
// meets it, what the meeting does, whether the axis wraps (and how a separation folds
// back), and whether a centre is inside. Along x and y a boundary is a pair of walls at 0
// and L or a periodic image; along z the floor below is the drive's (drive.hpp) and the
// boundary is what is above it (open, a lid) or a periodic image.
//
// A new kind is one file under granular/boundaries/ and one line in the registry
// (boundary.cpp), plus its keys in the scene schema. The engine asks only this interface;
// the pair kernels get the axis's Wrap.
#include <memory>
#include <string>
#include <string_view>

#include "granular/roots.hpp"

namespace lf {
class Scene;
}

namespace lf::granular {

// How separations fold back along an axis: the minimum image where periodic.
struct Wrap {
  bool periodic = false;
  double length = 0;
  // a separation of two spheres that touch (|r| about 1 or about L - 1)
  double image(double r) const {
    return r > 0.5 * length ? r - length : (r < -0.5 * length ? r + length : r);
  }
};

class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual std::string_view kind() const = 0;  // the scene's name for it ("ebc", "lid", ...)
  virtual Wrap wrap() const { return {}; }
  // Whether a sphere can hit it at all (false: periodic, open): the engine then asks no
  // contact times of it.
  virtual bool has_walls() const { return true; }
  // Time until a sphere (diameter 1) whose centre is at `pos`, moving at `v` with
  // acceleration `a` along the axis, touches a wall; kNever if it never does.
  virtual double time_to_contact(double pos, double v, double a) const = 0;
  // Whether the sphere touching a wall at `pos` moves into it (the collision is due).
  virtual bool approaching(double pos, double v) const = 0;
  // Normal restitution of the walls (1: elastic); the engine adds the TC model.
  virtual double restitution() const { return 1.0; }
  // Whether a centre at `pos` is inside, to within `tol`.
  virtual bool contains(double pos, double tol) const = 0;
};

// What a boundary's factory may read: the scene, the axis (0, 1, 2 = x, y, z) and the
// box length along it (+infinity for the open z axis).
struct BoundarySite {
  const Scene& scene;
  int axis;
  double length;
};

// The boundary of kind `kind` (the value of box.x_boundary, box.y_boundary or
// box.z_boundary). Throws InputError for a kind not registered for that axis and for bad
// keys of the kind's own.
std::unique_ptr<Boundary> make_boundary(std::string_view kind, const BoundarySite& site);

// The registered kinds (boundaries/*.cpp).
std::unique_ptr<Boundary> make_periodic(const BoundarySite& site);
std::unique_ptr<Boundary> make_elastic_walls(const BoundarySite& site);
std::unique_ptr<Boundary> make_dissipative_walls(const BoundarySite& site);
std::unique_ptr<Boundary> make_open_top(const BoundarySite& site);
std::unique_ptr<Boundary> make_lid(const BoundarySite& site);

}  // namespace lf::granular
