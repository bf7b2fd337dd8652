#pragma once
// Small helpers for observers' save()/restore(): a flat vector of doubles (or integers)
// as a 1-D dataset with its own netCDF-style dimension "<name>_n", so that empty series
// round-trip too.
#include <cstdint>
#include <string>
#include <vector>

#include "common/h5.hpp"

namespace lf::granular::obs_io {

inline void put(H5Writer& out, const std::string& group, const std::string& name,
                const std::vector<double>& v) {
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
  return in.real(group + "/" + name);
}
inline double get1(const H5Reader& in, const std::string& group, const std::string& name) {
  const auto v = in.real(group + "/" + name);
  return v.empty() ? 0.0 : v[0];
}

}  // namespace lf::granular::obs_io
