// The registry of boundary kinds: scene name, the axes it may stand on, its factory.
#include "granular/boundary.hpp"

#include <array>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/scene.hpp"

namespace lf::granular {

namespace {

struct Kind {
  std::string_view name;
  bool on_axis[3];  // x, y, z
  std::unique_ptr<Boundary> (*make)(const BoundarySite&);
};

constexpr std::array kKinds{
    Kind{"pbc", {true, true, true}, make_periodic},
    Kind{"ebc", {true, true, false}, make_elastic_walls},
    Kind{"dbc", {true, true, false}, make_dissipative_walls},
    Kind{"floor", {false, false, true}, make_open_top},
    Kind{"lid", {false, false, true}, make_lid},
};

}  // namespace

std::unique_ptr<Boundary> make_boundary(std::string_view kind, const BoundarySite& site) {
  static constexpr const char* keys[3] = {"box.x_boundary", "box.y_boundary", "box.z_boundary"};
  for (const Kind& k : kKinds)
    if (k.name == kind) {
      if (!k.on_axis[site.axis])
        throw InputError(fmt::format("{}: {}: \"{}\" is not a boundary for this axis",
                                     site.scene.origin(), keys[site.axis], kind));
      return k.make(site);
    }
  throw InputError(fmt::format("{}: {}: no boundary kind \"{}\"", site.scene.origin(),
                               keys[site.axis], kind));
}

}  // namespace lf::granular
