// A lid: a static flat top wall at z = box.lid_height above the floor's rest position, with
// restitution box.lid_restitution (1: elastic). What users of closed cells ask for; the
// floor below still moves with the drive (box.z_boundary = "lid").
#include <fmt/format.h>

#include "common/error.hpp"
#include "common/scene.hpp"
#include "granular/boundary.hpp"

namespace lf::granular {

namespace {

class Lid final : public Boundary {
 public:
  Lid(double height, double r) : top_(height - 0.5), r_(r) {}
  std::string_view kind() const override { return "lid"; }
  // gap to the lid: (top - pos) - v tau - a tau^2 / 2
  double time_to_contact(double pos, double v, double a) const override {
    return entering_root(top_ - pos, -v, -0.5 * a);
  }
  bool approaching(double, double v) const override { return v > 0.0; }
  double restitution() const override { return r_; }
  bool contains(double pos, double tol) const override { return pos <= top_ + tol; }

 private:
  double top_;  // highest centre
  double r_;
};

}  // namespace

std::unique_ptr<Boundary> make_lid(const BoundarySite& site) {
  const double h = site.scene.real("box.lid_height");
  if (!(h > 1.0))
    throw InputError(fmt::format("{}: box.lid_height: must be > 1 (one diameter above the floor) "
                                 "with box.z_boundary = \"lid\" (is {})",
                                 site.scene.origin(), h));
  return std::make_unique<Lid>(h, site.scene.real("box.lid_restitution"));
}

}  // namespace lf::granular
