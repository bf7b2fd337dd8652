// Text columns in HDF5 (the sweep summary's `boundary`), kept apart from h5.cpp's numeric
// writers: variable-length UTF-8 strings, which h5py reads as str and xarray as object.
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/h5_heap_check.hpp"
#include "common/h5_stored_size.hpp"

namespace lf {

namespace {
hid_t vlen_utf8() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}
// Closes the handles text() opened, on every way out (a guard may throw before H5Dread).
struct TextHandles {
  hid_t d, t, sp, mt = -1;
  ~TextHandles() {
    if (mt >= 0) H5Tclose(mt);
    H5Sclose(sp);
    H5Tclose(t);
    H5Dclose(d);
  }
};
}  // namespace

void H5Writer::text_dataset(const std::string& name, const std::vector<std::string>& values, const std::string& dim,
                            const std::string& description) {
  const std::string path = name.empty() || name[0] != '/' ? "/" + name : name;
  if (dim_size(dim[0] == '/' ? dim : "/" + dim) != values.size())
    throw std::logic_error(fmt::format("H5Writer: {} has {} values but its dimension {} another size", path,
                                       values.size(), dim));
  hsize_t n = values.size();
  const hid_t t = vlen_utf8();
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(static_cast<hid_t>(file_), path.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0) {
    H5Sclose(sp);
    H5Tclose(t);
    throw RunError(fmt::format("HDF5: cannot create {} in '{}'", path, partial_.string()));
  }
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  const herr_t s = n ? H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) : 0;
  attach(d, {dim}, name);
  H5Dclose(d);
  H5Sclose(sp);
  H5Tclose(t);
  if (s < 0) throw RunError(fmt::format("HDF5: cannot write {} in '{}'", path, partial_.string()));
  attr(path, "description", description);
  attr(path, "long_name", description);
}

std::vector<std::string> H5Reader::text(const std::string& name) const {
  if (!exists(name)) throw InputError(fmt::format("'{}' has no dataset '{}'", path_.string(), name));
  (void)count(name, sizeof(std::string) + sizeof(char*));  // a damaged shape is refused before any buffer
  const hid_t d = H5Dopen2(static_cast<hid_t>(file_), name.c_str(), H5P_DEFAULT);
  if (d < 0) throw InputError(fmt::format("'{}': cannot open dataset '{}'", path_.string(), name));
  TextHandles h{d, H5Dget_type(d), H5Dget_space(d)};
  const hid_t t = h.t, sp = h.sp;
  hsize_t n = 0;
  bool ok = H5Tget_class(t) == H5T_STRING && H5Sget_simple_extent_ndims(sp) == 1;
  std::vector<std::string> v;
  if (ok) {
    H5Sget_simple_extent_dims(sp, &n, nullptr);
    v.resize(n);
    const hid_t mt = h.mt = H5Tcopy(H5T_C_S1);
    H5Tset_cset(mt, H5Tget_cset(t));  // no ASCII <-> UTF-8 conversion
    if (H5Tis_variable_str(t) > 0) {
      // a damaged heap can hang libhdf5 (h5_heap_check.hpp)
      const std::string what = "dataset '" + name + "'";
      if (!check_vlen_references(file_, d, path_, what)) check_heaps(what);
      H5Tset_size(mt, H5T_VARIABLE);
      std::vector<char*> buf(n, nullptr);
      ok = n == 0 || H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
      if (ok && n) {
        for (hsize_t i = 0; i < n; ++i) v[i] = buf[i] ? buf[i] : "";
        H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, buf.data());
      }
    } else {
      const std::size_t w = H5Tget_size(t);
      // a damaged width or layout must not reach H5Dread (h5_stored_size.hpp)
      (void)count(name, w + sizeof(std::string));
      check_stored_size(d, path_, name);
      check_chunks_once(d, name);
      H5Tset_size(mt, w);
      H5Tset_strpad(mt, H5T_STR_NULLPAD);  // NULLTERM would drop a full-width last character
      std::vector<char> buf(n * w + 1, '\0');
      ok = n == 0 || H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0;
      for (hsize_t i = 0; ok && i < n; ++i) {
        std::string e(buf.data() + i * w, w);
        v[i] = e.substr(0, e.find('\0'));
        while (!v[i].empty() && v[i].back() == ' ') v[i].pop_back();
      }
    }
  }
  if (!ok) throw InputError(fmt::format("'{}': dataset '{}' is not a 1-D text column", path_.string(), name));
  return v;
}

}  // namespace lf
