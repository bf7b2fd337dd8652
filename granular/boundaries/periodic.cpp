// A periodic axis: no walls; separations take the minimum image.
#include "granular/boundary.hpp"

namespace lf::granular {

namespace {

class Periodic final : public Boundary {
 public:
  explicit Periodic(double length) : length_(length) {}
  std::string_view kind() const override { return "pbc"; }
  Wrap wrap() const override { return {true, length_}; }
  bool has_walls() const override { return false; }
  double time_to_contact(double, double, double) const override { return kNever; }
  bool approaching(double, double) const override { return false; }
  bool contains(double, double) const override { return true; }

 private:
  double length_;
};

}  // namespace

std::unique_ptr<Boundary> make_periodic(const BoundarySite& site) {
  return std::make_unique<Periodic>(site.length);
}

}  // namespace lf::granular
