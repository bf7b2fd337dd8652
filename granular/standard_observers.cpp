#include "granular/standard_observers.hpp"

#include "granular/observers/centre_of_mass_observer.hpp"
#include "granular/observers/columns_observer.hpp"
#include "granular/observers/fields_observer.hpp"
#include "granular/observers/xyz_snapshot_observer.hpp"

namespace lf::granular {

// One line per observer (granular/observers/), each switched by its observe.* key.
std::vector<std::unique_ptr<Observer>> make_standard_observers(const Scene& scene) {
  std::vector<std::unique_ptr<Observer>> out;
  if (scene.boolean("observe.fields"))
    out.push_back(std::make_unique<FieldsObserver>(FieldsObserver::Config::from_scene(scene)));
  if (scene.boolean("observe.columns"))
    out.push_back(std::make_unique<ColumnsObserver>(ColumnsObserver::Config::from_scene(scene)));
  if (scene.boolean("observe.com"))
    out.push_back(std::make_unique<CentreOfMassObserver>(CentreOfMassObserver::interval_from_scene(scene)));
  if (scene.real("observe.xyz_every") > 0)
    out.push_back(std::make_unique<XyzSnapshotObserver>(scene.real("observe.xyz_every"),
                                                        scene.str("observe.xyz_file")));
  return out;
}

}  // namespace lf::granular
