// Above the floor, nothing: the vibrated bed's open top (box.z_boundary = "floor").
#include "granular/boundary.hpp"

namespace lf::granular {

namespace {

class OpenTop final : public Boundary {
 public:
  std::string_view kind() const override { return "floor"; }
  bool has_walls() const override { return false; }
  double time_to_contact(double, double, double) const override { return kNever; }
  bool approaching(double, double) const override { return false; }
  bool contains(double, double) const override { return true; }
};

}  // namespace

std::unique_ptr<Boundary> make_open_top(const BoundarySite&) { return std::make_unique<OpenTop>(); }

}  // namespace lf::granular
