#pragma once
// Small helpers for observers' save()/restore(): a flat vector of doubles (or integers)
// as a 1-D dataset with its own netCDF-style dimension "<name>_n", so that empty series
// round-trip too; or, when the same values were written as output just before, a scalar
// placeholder naming that dataset (attribute same_as; read back flat).
#include <cstdint>
#include <string>
#include <vector>

#include "common/h5.hpp"
#include "common/scene.hpp"

namespace lf::granular {
// observe.mean_precision: how mean velocities and densities of the series are stored.
// float32 keeps 7 digits (far below the sampling noise of a mean over a few dozen
// spheres) and halves the series' bytes; counts are always integers.
inline H5Store mean_store_from_scene(const Scene& s) {
  return s.str("observe.mean_precision") == "float32" ? H5Store::F32 : H5Store::F64;
}
}  // namespace lf::granular

namespace lf::granular::obs_io {

inline void put(H5Writer& out, const std::string& group, const std::string& name,
                const std::vector<double>& v) {
  // a series the run file already holds as output is named, not stored again: a scalar
  // placeholder whose attribute same_as gives the output dataset (get() follows it)
  if (const std::string at = out.written_as(v); !at.empty()) {
    out.dataset(group + "/" + name, std::vector<double>{0.0}, {}, "",
                "checkpoint copy of the dataset named by the attribute same_as");
    out.attr(group + "/" + name, "same_as", at);
    return;
  }
  out.dimension(group + "/" + name + "_n", v.size());
  out.dataset(group + "/" + name, v, {name + "_n"}, "", "");
}
inline void put(H5Writer& out, const std::string& group, const std::string& name,
                const std::vector<std::int64_t>& v) {
  out.dimension(group + "/" + name + "_n", v.size());
  out.dataset(group + "/" + name, v, {name + "_n"}, "", "");
}
inline void put(H5Writer& out, const std::string& group, const std::string& name, double x) {
  out.dataset(group + "/" + name, std::vector<double>{x}, {}, "", "");
}
inline std::vector<double> get(const H5Reader& in, const std::string& group, const std::string& name) {
  const std::string p = group + "/" + name;
  return in.has_attr(p, "same_as") ? in.real(in.attr_string(p, "same_as")) : in.real(p);
}
// The comma-separated names of a checkpoint's `names` attribute.
inline std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto c = text.find(',', pos);
    out.push_back(text.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  return out;
}
inline double get1(const H5Reader& in, const std::string& group, const std::string& name) {
  const auto v = in.real(group + "/" + name);
  return v.empty() ? 0.0 : v[0];
}

}  // namespace lf::granular::obs_io
