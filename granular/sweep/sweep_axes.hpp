#pragma once
// sweep.axes: further sweep axes over any scalar key of the granular scene.
//
//   axes = ["drive.amplitude = [0.1, 0.2]", "particles.restitution = [0.9, 0.95]"]
//
// Each entry is one TOML assignment of a list: the key and the values it takes. Every value
// is checked against the granular schema (type and range) when the sweep is loaded, so a bad
// value is named before any point runs.
#include <string>
#include <vector>

#include "granular/sweep/sweep_plan.hpp"

namespace lf::granular::sweep {

struct Axis {
  std::string key;
  std::vector<AxisValue> values;
};

// `entries`: sweep.axes; `sets`: sweep.set (a key may not be in both); `origin`: the sweep
// file, for messages. Throws InputError naming the file, sweep.axes, the entry and the key.
std::vector<Axis> parse_axes(const std::vector<std::string>& entries, const std::vector<std::string>& sets,
                             const std::string& origin);

// Every combination of the axes' values (the product, the first axis slowest); one empty
// combination when there are no axes.
std::vector<std::vector<AxisValue>> axis_combinations(const std::vector<Axis>& axes);

}  // namespace lf::granular::sweep
