// Two flat walls at 0 and L along x or y (no acceleration along the axis): elastic (ebc)
// or dissipative with restitution box.wall_restitution (dbc).
#include "common/scene.hpp"
#include "granular/boundary.hpp"

namespace lf::granular {

namespace {

class Walls final : public Boundary {
 public:
  Walls(std::string_view kind, double length, double r) : kind_(kind), length_(length), r_(r) {}
  std::string_view kind() const override { return kind_; }
  double time_to_contact(double pos, double v, double) const override {
    if (v > 0) return entering_root(length_ - 0.5 - pos, -v, 0.0);
    if (v < 0) return entering_root(pos - 0.5, v, 0.0);
    return kNever;
  }
  bool approaching(double pos, double v) const override {
    return pos < 0.5 * length_ ? v < 0.0 : v > 0.0;
  }
  double restitution() const override { return r_; }
  bool contains(double pos, double tol) const override {
    return pos >= 0.5 - tol && pos <= length_ - 0.5 + tol;
  }

 private:
  std::string_view kind_;
  double length_, r_;
};

}  // namespace

std::unique_ptr<Boundary> make_elastic_walls(const BoundarySite& site) {
  return std::make_unique<Walls>("ebc", site.length, 1.0);
}

std::unique_ptr<Boundary> make_dissipative_walls(const BoundarySite& site) {
  return std::make_unique<Walls>("dbc", site.length, site.scene.real("box.wall_restitution"));
}

}  // namespace lf::granular
