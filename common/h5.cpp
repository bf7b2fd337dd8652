#include "common/h5.hpp"
#include "common/h5_heap_check.hpp"
#include "common/h5_probe.hpp"
#include "common/h5_stored_size.hpp"
#include "common/machine.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cerrno>
#include <cstring>
#include <functional>
#include <string_view>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf {

namespace fs = std::filesystem;

namespace {

struct Quiet {  // HDF5 prints its own error stack unless told not to; we throw instead.
  Quiet() {
    // No library shutdown at exit: after a failed write (full disk) the file cannot be
    // closed, and HDF5 1.10's exit handler then crashes closing it again. Every file is
    // closed by its writer or reader before exit.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
void quiet_once() { static Quiet q; }

void check(herr_t s, const std::string& what) {
  if (s < 0) throw RunError("HDF5: " + what);
}
hid_t checked(hid_t h, const std::string& what) {
  if (h < 0) throw RunError("HDF5: " + what);
  return h;
}
// Whether every component of `p` exists, as H5Lexists requires.
bool path_exists(hid_t file, const std::string& p) {
  std::size_t pos = 0;
  while (true) {
    const auto next = p.find('/', pos + 1);
    const std::string cur = p.substr(0, next);
    if (!cur.empty() && cur != "/" && H5Lexists(file, cur.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next;
  }
}

// Reading: an object that exists but cannot be opened is a damaged input file.
hid_t readable(hid_t h, const std::filesystem::path& file, const std::string& object) {
  if (h < 0) throw InputError(fmt::format("'{}': cannot read '{}' (damaged file?)", file.string(), object));
  return h;
}

std::string parent_of(const std::string& path) {
  const auto p = path.rfind('/');
  if (p == std::string::npos || p == 0) return "/";
  return path.substr(0, p);
}

std::string absolute(const std::string& name, const std::string& group) {
  if (!name.empty() && name[0] == '/') return name;
  return group == "/" ? "/" + name : group + "/" + name;
}

hid_t utf8_string_type() {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

void write_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t t = utf8_string_type();
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = checked(H5Acreate2(obj, name.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name);
  const char* p = value.c_str();
  check(H5Awrite(a, t, &p), "write attribute " + name);
  H5Aclose(a);
  H5Sclose(sp);
  H5Tclose(t);
}

template <class T>
void write_num_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, T value) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t a = checked(H5Acreate2(obj, name.c_str(), file_type, sp, H5P_DEFAULT, H5P_DEFAULT),
                    "attribute " + name);
  check(H5Awrite(a, mem_type, &value), "write attribute " + name);
  H5Aclose(a);
  H5Sclose(sp);
}

// Chunked storage with shuffle + deflate and the Fletcher32 checksum (last, so that it
// covers the bytes on disk). Chunks of about 256 KiB (64 KiB for series, whose last,
// partial chunk is rewritten at each append). H5P_DEFAULT (contiguous) for empty data.
hid_t array_dcpl(const std::vector<hsize_t>& shape, std::size_t elem_bytes, bool unlimited) {
  const hsize_t target = (unlimited ? 65536 : 262144) / elem_bytes;
  std::vector<hsize_t> ch(shape.size());
  for (std::size_t d = 0; d < shape.size(); ++d) {
    if (shape[d] == 0 && !(unlimited && d == 0)) return H5P_DEFAULT;
    ch[d] = std::max<hsize_t>(shape[d], 1);
  }
  if (ch.empty()) return H5P_DEFAULT;
  for (std::size_t d = 0; d < ch.size(); ++d) {
    hsize_t rest = 1;
    for (std::size_t e = d + 1; e < ch.size(); ++e) rest *= ch[e];
    const hsize_t c = std::max<hsize_t>(1, target / rest);
    ch[d] = (unlimited && d == 0) ? c : std::min(ch[d], c);
  }
  hid_t p = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(p, static_cast<int>(ch.size()), ch.data());
  H5Pset_shuffle(p);
  H5Pset_deflate(p, 1);  // level 1: nearly all of level 6's gain (measured) at far less time
  H5Pset_fletcher32(p);
  return p;
}
void close_plist(hid_t p) {
  if (p != H5P_DEFAULT) H5Pclose(p);
}

hid_t file_type(H5Store s) {
  switch (s) {
    case H5Store::F32: return H5T_IEEE_F32LE;
    case H5Store::I64: return H5T_STD_I64LE;
    case H5Store::F64: break;
  }
  return H5T_IEEE_F64LE;
}

}  // namespace

// ---------------- H5Writer ----------------

H5Writer::H5Writer(fs::path final_path, H5Mode mode) : final_(std::move(final_path)), mode_(mode) {
  quiet_once();
  partial_ = final_;
  if (mode_ != H5Mode::Update) partial_ += ".partial";
  if (final_.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(final_.parent_path(), ec);
    if (ec) throw InputError(fmt::format("cannot create directory '{}': {}", final_.parent_path().string(), ec.message()));
  }
  if (mode_ == H5Mode::Update && !fs::exists(final_)) {
    mode_ = H5Mode::Create;  // "Create if it does not exist": published at its first whole state
    partial_ += ".partial";
  }
  if (mode_ == H5Mode::Update) {
    file_ = H5Fopen(final_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) throw InputError(fmt::format("cannot open '{}' for writing (not an HDF5 file?)", final_.string()));
    return;
  }
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(fapl, H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST);
  // Track creation order, as netCDF-4 files do, so readers list variables in writing order.
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Pset_attr_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  file_ = H5Fcreate(partial_.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  H5Pclose(fapl);
  H5Pclose(fcpl);
  if (file_ < 0) throw InputError(fmt::format("cannot create output file '{}'", partial_.string()));
}

H5Writer::~H5Writer() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5Writer::group(const std::string& path) {
  if (path.empty() || path == "/") return;
  std::string cur;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    const auto next = path.find('/', pos + 1);
    cur = path.substr(0, next);
    if (!cur.empty() && cur != "/" && H5Lexists(file_, cur.c_str(), H5P_DEFAULT) <= 0) {
      hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
      H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
      hid_t g = checked(H5Gcreate2(file_, cur.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), "group " + cur);
      H5Gclose(g);
      H5Pclose(gcpl);
    }
    pos = next;
  }
}

std::size_t H5Writer::dim_size(const std::string& dim_path) const {
  hid_t d = H5Dopen2(file_, dim_path.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::logic_error("H5Writer: dimension '" + dim_path + "' must be made before use");
  hid_t sp = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return n;
}

void H5Writer::attach(std::int64_t dset, const std::vector<std::string>& dims, const std::string& name) {
  const std::string grp = parent_of(absolute(name, "/"));
  for (unsigned i = 0; i < dims.size(); ++i) {
    const std::string dp = absolute(dims[i], grp);
    hid_t ds = checked(H5Dopen2(file_, dp.c_str(), H5P_DEFAULT), "open scale " + dp);
    check(H5DSattach_scale(dset, ds, i), "attach scale " + dp + " to " + name);
    H5Dclose(ds);
  }
}

namespace {
void describe(hid_t obj, const std::string& units, const std::string& description) {
  if (!units.empty()) write_string_attr(obj, "units", units);
  if (!description.empty()) {
    write_string_attr(obj, "description", description);
    write_string_attr(obj, "long_name", description);
  }
}
}  // namespace

void H5Writer::scale(const std::string& name, const std::vector<double>& values,
                     const std::string& units, const std::string& description) {
  const std::string path = absolute(name, "/");
  group(parent_of(path));
  hsize_t n = values.size();
  if (reuse(path, {values.size()})) {
    hid_t d = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
    if (n) check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + path);
    H5Dclose(d);
    return;
  }
  hid_t sp = H5Screate_simple(1, &n, nullptr);
  hid_t dcpl = array_dcpl({n}, sizeof(double), false);
  hid_t d = checked(H5Dcreate2(file_, path.c_str(), H5T_IEEE_F64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "create " + path);
  close_plist(dcpl);
  if (n) check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + path);
  const std::string leaf = path.substr(path.rfind('/') + 1);
  check(H5DSset_scale(d, leaf.c_str()), "make scale " + path);
  describe(d, units, description);
  H5Dclose(d);
  H5Sclose(sp);
}

void H5Writer::dimension(const std::string& name, std::size_t size) {
  const std::string path = absolute(name, "/");
  group(parent_of(path));
  if (reuse(path, {size})) return;
  hsize_t n = size;
  hid_t sp = H5Screate_simple(1, &n, nullptr);
  hid_t d = checked(H5Dcreate2(file_, path.c_str(), H5T_IEEE_F32BE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "create " + path);
  // netCDF-4's marker for a dimension that has no coordinate variable.
  check(H5DSset_scale(d, "This is a netCDF dimension but not a netCDF variable."), "make dim " + path);
  H5Dclose(d);
  H5Sclose(sp);
}

namespace {
template <class T>
void write_dataset(hid_t file, H5Writer& w, const std::string& name, const std::vector<T>& data,
                   const std::vector<std::string>& dims, const std::string& units,
                   const std::string& description, hid_t ftype, hid_t mtype,
                   const std::function<std::size_t(const std::string&)>& size_of,
                   const std::function<void(hid_t)>& attach,
                   const std::function<bool(const std::string&, const std::vector<std::size_t>&)>& reuse) {
  const std::string path = absolute(name, "/");
  w.group(parent_of(path));
  std::vector<hsize_t> shape;
  std::vector<std::size_t> ushape;
  std::size_t total = 1;
  for (auto& dname : dims) {
    shape.push_back(size_of(absolute(dname, parent_of(path))));
    ushape.push_back(shape.back());
    total *= shape.back();
  }
  if (total != data.size())
    throw std::logic_error(fmt::format("H5Writer: {} has {} values but its dimensions hold {}", path,
                                       data.size(), total));
  if (reuse(path, ushape)) {  // same shape: overwrite in place
    hid_t d = checked(H5Dopen2(file, path.c_str(), H5P_DEFAULT), "open " + path);
    if (!data.empty()) check(H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + path);
    H5Dclose(d);
    return;
  }
  hid_t sp = dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(shape.size()), shape.data(), nullptr);
  hid_t dcpl = array_dcpl(shape, H5Tget_size(ftype), false);
  hid_t d = checked(H5Dcreate2(file, path.c_str(), ftype, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "create " + path);
  close_plist(dcpl);
  if (!data.empty()) check(H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + path);
  attach(d);
  describe(d, units, description);
  H5Dclose(d);
  H5Sclose(sp);
}
}  // namespace

namespace {
std::size_t content_hash(const std::vector<double>& data) {
  return std::hash<std::string_view>{}(
      std::string_view(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(double)));
}
}  // namespace

void H5Writer::dataset(const std::string& name, const std::vector<double>& data,
                       const std::vector<std::string>& dims, const std::string& units,
                       const std::string& description, H5Store store) {
  write_dataset<double>(file_, *this, name, data, dims, units, description, file_type(store), H5T_NATIVE_DOUBLE,
                        [this](const std::string& p) { return dim_size(p); },
                        [&](hid_t d) { attach(d, dims, name); },
                        [this](const std::string& p, const std::vector<std::size_t>& sh) { return reuse(p, sh); });
  if (data.size() >= kShareMin) {
    // one entry per dataset: a run file rewrites the same datasets at every checkpoint
    const std::string path = absolute(name, "/");
    std::erase_if(written_, [&](const auto& e) { return e.second == path; });
    written_.emplace(content_hash(data), path);
  }
}

std::string H5Writer::written_as(const std::vector<double>& data) const {
  if (data.size() < kShareMin) return {};
  const auto [lo, hi] = written_.equal_range(content_hash(data));
  for (auto it = lo; it != hi; ++it) {
    // the hash only nominates: the stored values must be the same, read back and compared
    hid_t d = H5Dopen2(file_, it->second.c_str(), H5P_DEFAULT);
    if (d < 0) continue;
    hid_t sp = H5Dget_space(d);
    const hssize_t n = H5Sget_simple_extent_npoints(sp);
    H5Sclose(sp);
    bool same = n == static_cast<hssize_t>(data.size());
    if (same) {
      std::vector<double> stored(data.size());
      same = H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, stored.data()) >= 0 &&
             std::memcmp(stored.data(), data.data(), data.size() * sizeof(double)) == 0;
    }
    H5Dclose(d);
    if (same) return it->second;
  }
  return {};
}

void H5Writer::dataset(const std::string& name, const std::vector<std::int64_t>& data,
                       const std::vector<std::string>& dims, const std::string& units,
                       const std::string& description) {
  write_dataset<std::int64_t>(file_, *this, name, data, dims, units, description, H5T_STD_I64LE,
                              H5T_NATIVE_INT64, [this](const std::string& p) { return dim_size(p); },
                              [&](hid_t d) { attach(d, dims, name); },
                              [this](const std::string& p, const std::vector<std::size_t>& sh) { return reuse(p, sh); });
}

void H5Writer::string_dataset(const std::string& name, const std::string& text, const std::string& description) {
  const std::string path = absolute(name, "/");
  group(parent_of(path));
  if (exists(path)) H5Ldelete(file_, path.c_str(), H5P_DEFAULT);
  hid_t t = utf8_string_type();
  hid_t sp = H5Screate(H5S_SCALAR);
  hid_t d = checked(H5Dcreate2(file_, path.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + path);
  const char* p = text.c_str();
  check(H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "write " + path);
  describe(d, "", description);
  H5Dclose(d);
  H5Sclose(sp);
  H5Tclose(t);
}

namespace {
hid_t open_object(hid_t file, const std::string& object) {
  return checked(H5Oopen(file, object.empty() ? "/" : object.c_str(), H5P_DEFAULT), "open " + object);
}
}  // namespace

void H5Writer::attr(const std::string& object, const std::string& name, const std::string& value) {
  hid_t o = open_object(file_, object);
  write_string_attr(o, name, value);
  H5Oclose(o);
}
void H5Writer::attr(const std::string& object, const std::string& name, double value) {
  hid_t o = open_object(file_, object);
  write_num_attr(o, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value);
  H5Oclose(o);
}
void H5Writer::attr(const std::string& object, const std::string& name, std::int64_t value) {
  hid_t o = open_object(file_, object);
  write_num_attr(o, name, H5T_STD_I64LE, H5T_NATIVE_INT64, value);
  H5Oclose(o);
}

bool H5Writer::exists(const std::string& p) const { return path_exists(file_, p); }

void H5Writer::remove(const std::string& path) {
  if (exists(path)) check(H5Ldelete(file_, path.c_str(), H5P_DEFAULT), "remove " + path);
}

void H5Writer::move(const std::string& from, const std::string& to) {
  check(H5Lmove(file_, from.c_str(), file_, to.c_str(), H5P_DEFAULT, H5P_DEFAULT), "rename " + from + " to " + to);
}

bool H5Writer::reuse(const std::string& path, const std::vector<std::size_t>& shape) {
  if (!exists(path)) return false;
  hid_t d = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
  bool same = false;
  if (d >= 0) {
    hid_t sp = H5Dget_space(d);
    const int nd = H5Sget_simple_extent_ndims(sp);
    std::vector<hsize_t> dims(std::max(nd, 0)), maxd(std::max(nd, 0));
    if (nd > 0) H5Sget_simple_extent_dims(sp, dims.data(), maxd.data());
    same = nd == static_cast<int>(shape.size());
    for (int k = 0; same && k < nd; ++k) same = dims[k] == shape[k] && maxd[k] == dims[k];
    H5Sclose(sp);
    H5Dclose(d);
  }
  if (!same) check(H5Ldelete(file_, path.c_str(), H5P_DEFAULT), "replace " + path);
  return same;
}

namespace {
// Extend the unlimited first axis of `d` (rest: the fixed shape of one row) by `rows` and
// write them.
void extend_and_write(hid_t d, const std::string& path, const void* data, hid_t mtype, hsize_t rows,
                      const std::vector<hsize_t>& rest) {
  if (rows == 0) return;
  hid_t sp = H5Dget_space(d);
  std::vector<hsize_t> dims(rest.size() + 1);
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  const hsize_t at = dims[0];
  dims[0] += rows;
  check(H5Dset_extent(d, dims.data()), "extend " + path);
  std::vector<hsize_t> start(dims.size(), 0), count(dims.size());
  start[0] = at;
  count[0] = rows;
  for (std::size_t k = 0; k < rest.size(); ++k) count[k + 1] = rest[k];
  hid_t fs = H5Dget_space(d);
  H5Sselect_hyperslab(fs, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  hid_t ms = H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr);
  const herr_t s = H5Dwrite(d, mtype, ms, fs, H5P_DEFAULT, data);
  H5Sclose(ms);
  H5Sclose(fs);
  check(s, "append to " + path);
}
hid_t create_series(hid_t file, const std::string& path, hid_t ftype, const std::vector<hsize_t>& rest) {
  std::vector<hsize_t> dims{0}, maxd{H5S_UNLIMITED};
  for (auto r : rest) dims.push_back(r), maxd.push_back(r);
  hid_t sp = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxd.data());
  hid_t dcpl = array_dcpl(dims, H5Tget_size(ftype), true);
  hid_t d = checked(H5Dcreate2(file, path.c_str(), ftype, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT), "create " + path);
  close_plist(dcpl);
  H5Sclose(sp);
  return d;
}
}  // namespace

void H5Writer::append_scale(const std::string& name, const std::vector<double>& values,
                            const std::string& units, const std::string& description) {
  const std::string path = absolute(name, "/");
  group(parent_of(path));
  hid_t d;
  if (exists(path)) {
    d = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  } else {
    d = create_series(file_, path, H5T_IEEE_F64LE, {});
    const std::string leaf = path.substr(path.rfind('/') + 1);
    check(H5DSset_scale(d, leaf.c_str()), "make scale " + path);
    describe(d, units, description);
  }
  try {
    extend_and_write(d, path, values.data(), H5T_NATIVE_DOUBLE, values.size(), {});
  } catch (...) {
    H5Dclose(d);
    throw;
  }
  H5Dclose(d);
}

void H5Writer::append(const std::string& name, const std::vector<double>& data,
                      const std::vector<std::string>& dims, const std::string& units,
                      const std::string& description, H5Store store) {
  if (dims.empty()) throw std::logic_error("H5Writer::append: " + name + " needs a series dimension");
  const std::string path = absolute(name, "/");
  group(parent_of(path));
  std::vector<hsize_t> rest;
  hsize_t per_row = 1;
  for (std::size_t k = 1; k < dims.size(); ++k) {
    rest.push_back(dim_size(absolute(dims[k], parent_of(path))));
    per_row *= rest.back();
  }
  if (per_row == 0 ? !data.empty() : data.size() % per_row != 0)
    throw std::logic_error(fmt::format("H5Writer: {} gets {} values, not whole rows of {}", path, data.size(), per_row));
  hid_t d;
  if (exists(path)) {
    d = checked(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), "open " + path);
  } else {
    d = create_series(file_, path, file_type(store), rest);
    try {
      attach(d, dims, name);
    } catch (...) {
      H5Dclose(d);
      throw;
    }
    describe(d, units, description);
  }
  try {
    extend_and_write(d, path, data.data(), H5T_NATIVE_DOUBLE, per_row ? data.size() / per_row : 0, rest);
  } catch (...) {
    H5Dclose(d);
    throw;
  }
  H5Dclose(d);
}

namespace {
struct SeriesVisit {
  std::vector<std::pair<std::string, std::size_t>> out;
};
herr_t visit_series(hid_t g, const char* name, const H5L_info_t* /*info*/, void* data) {
  hid_t o = H5Oopen(g, name, H5P_DEFAULT);
  if (o < 0) return 0;
  if (H5Iget_type(o) == H5I_DATASET) {
    hid_t sp = H5Dget_space(o);
    const int nd = H5Sget_simple_extent_ndims(sp);
    if (nd >= 1) {
      std::vector<hsize_t> dims(nd), maxd(nd);
      H5Sget_simple_extent_dims(sp, dims.data(), maxd.data());
      if (maxd[0] == H5S_UNLIMITED)
        static_cast<SeriesVisit*>(data)->out.emplace_back("/" + std::string(name), dims[0]);
    }
    H5Sclose(sp);
  }
  H5Oclose(o);
  return 0;
}
}  // namespace

std::vector<std::pair<std::string, std::size_t>> H5Writer::series_lengths() const {
  SeriesVisit v;
  check(H5Lvisit(file_, H5_INDEX_NAME, H5_ITER_INC, visit_series, &v), "list the series");
  return v.out;
}

void H5Writer::truncate(const std::string& name, std::size_t rows) {
  hid_t d = checked(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name);
  hid_t sp = H5Dget_space(d);
  const int nd = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> dims(std::max(nd, 1));
  H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  dims[0] = rows;
  const herr_t s = H5Dset_extent(d, dims.data());
  H5Dclose(d);
  check(s, "truncate " + name);
}

namespace {
int posix_fd(hid_t file) {  // -1 unless the file is an ordinary POSIX file
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || handle == nullptr) return -1;  // not a POSIX file
  return *static_cast<int*>(handle);
}
}  // namespace

void H5Writer::reserve(std::uint64_t bytes) {
  const int fd = posix_fd(file_);
  struct stat st {};
  if (fd < 0 || fstat(fd, &st) != 0) return;
  const int e = posix_fallocate(fd, st.st_size, static_cast<off_t>(bytes));
  if (e == 0) return;
  if (ftruncate(fd, st.st_size) != 0) {  // give back a partial extension; the file is as it was
  }
  throw RunError(fmt::format("no room for {} more bytes in '{}' ({})", bytes, partial_.string(), std::strerror(e)));
}

// After a flush: the file ends where HDF5's allocated space ends (HDF5 does not see the
// bytes reserve() added, so it would not cut them itself).
static void give_back_reserve(hid_t file) {
  const int fd = posix_fd(file);
  haddr_t eoa = 0;
  struct stat st {};
  if (fd < 0 || H5Fget_eoa(file, &eoa) < 0 || fstat(fd, &st) != 0) return;
  if (static_cast<haddr_t>(st.st_size) > eoa && ftruncate(fd, static_cast<off_t>(eoa)) != 0) {
  }
}

void H5Writer::flush() {
  if (file_ < 0) return;
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush " + partial_.string());
  if (mode_ != H5Mode::Replace) give_back_reserve(file_);
}

void H5Writer::publish() {
  if (mode_ != H5Mode::Create || partial_ == final_ || file_ < 0) return;
  flush();
  std::error_code ec;
  fs::rename(partial_, final_, ec);
  if (ec) throw RunError(fmt::format("cannot rename '{}' to '{}': {}", partial_.string(), final_.string(), ec.message()));
  partial_ = final_;
}

void H5Writer::commit() {
  if (committed_) return;
  if (mode_ != H5Mode::Replace) flush();
  check(H5Fclose(file_), "close " + partial_.string());
  file_ = -1;
  committed_ = true;
  if (partial_ == final_) return;  // the file itself was written (Update, or Create published)
  committed_ = false;
  std::error_code ec;
  fs::rename(partial_, final_, ec);
  if (ec) throw RunError(fmt::format("cannot rename '{}' to '{}': {}", partial_.string(), final_.string(), ec.message()));
  committed_ = true;
}

// ---------------- H5Reader ----------------

namespace {
// Whether libhdf5's last error stack holds "unable to lock file".
bool lock_failed() {
  bool locked = false;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
        if (e->min_num == H5E_CANTLOCKFILE) *static_cast<bool*>(data) = true;
        return 0;
      },
      &locked);
  return locked;
}
}  // namespace

H5Reader::H5Reader(const fs::path& path) : path_(path) {
  quiet_once();
  if (std::error_code ec; !fs::exists(path, ec)) throw InputError(fmt::format("no such file '{}'", path.string()));
  refused_ = probe_in_child(path).refused;  // libhdf5 may crash on damaged metadata: let it do so elsewhere first
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  // A checking process that another thread started may for a moment hold a copy of this
  // file's descriptor, and with it libhdf5's lock on it (h5_probe.hpp): try again, briefly,
  // when the lock is what failed.
  for (int retry = 0; file_ < 0 && retry < 3 && lock_failed(); ++retry) {
    ::usleep(20000);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  if (file_ < 0) throw InputError(fmt::format("'{}' is not a readable HDF5 file", path.string()));
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5Reader::exists(const std::string& p) const { return path_exists(file_, p); }

void H5Reader::check_chunks_once(std::int64_t dataset, const std::string& name) const {
  if (chunks_checked_.count(name)) return;
  check_checksummed_chunks(dataset, path_, name);
  chunks_checked_.insert(name);
}

std::string H5Reader::refused(const std::string& name) const {
  if (refused_.empty()) return {};
  const auto it = refused_.find(!name.empty() && name[0] == '/' ? name : "/" + name);
  return it == refused_.end() ? std::string() : it->second;
}

namespace {
bool is_numeric(hid_t d) {
  hid_t t = H5Dget_type(d);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  return c == H5T_INTEGER || c == H5T_FLOAT;
}
// A numeric dataset that fails to read: its chunks fail the Fletcher32 checksum or do not
// decompress (the file was damaged after it was written).
std::string damaged(const fs::path& file, const std::string& name) {
  return fmt::format("'{}': dataset '{}' is damaged: its data fail the checksum or cannot be decoded",
                     file.string(), name);
}
// A dataset is read whole, so its claimed shape is checked before the buffer is made: a
// damaged dataspace (the h5 fuzz target found /checkpoint/t claiming 7e16 doubles) must be
// refused, not met with bad_alloc or the kernel's OOM killer. The limit is half this machine's
// physical memory.
void check_read_size(const fs::path& file, const std::string& name, std::size_t n, std::size_t element) {
  const double memory = physical_memory_bytes();
  const double limit = memory > 0 ? 0.5 * memory : 1e9;
  const double bytes = static_cast<double>(n) * static_cast<double>(element);
  if (bytes > limit)
    throw InputError(fmt::format("'{}': dataset '{}' claims {} values ({:.3g} bytes), more than the limit for one "
                                 "read, {:.3g} bytes (half this machine's memory): a damaged file?",
                                 file.string(), name, n, bytes, limit));
}
hid_t open_dataset(hid_t file, const H5Reader& r, const std::string& name) {
  if (const std::string m = r.refused(name); !m.empty()) throw InputError(m);
  if (!r.exists(name)) throw InputError(fmt::format("'{}' has no dataset '{}'", r.path().string(), name));
  return readable(H5Dopen2(file, name.c_str(), H5P_DEFAULT), r.path(), name);
}
// A dataset about to be read as numbers: opened, and its stored size checked (h5_stored_size.hpp).
hid_t open_numbers(hid_t file, const H5Reader& r, const std::string& name) {
  const hid_t d = open_dataset(file, r, name);
  try {
    check_stored_size(d, r.path(), name);
    r.check_chunks_once(d, name);
  } catch (...) {
    H5Dclose(d);
    throw;
  }
  return d;
}
}  // namespace

std::vector<std::size_t> H5Reader::shape(const std::string& name) const {
  hid_t d = open_dataset(file_, *this, name);
  hid_t sp = H5Dget_space(d);
  const int nd = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> dims(std::max(nd, 0));
  if (nd > 0) H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(d);
  return {dims.begin(), dims.end()};
}

std::size_t H5Reader::count(const std::string& name, std::size_t element) const {
  std::size_t n = 1;
  for (auto s : shape(name)) n = s != 0 && n > SIZE_MAX / s ? SIZE_MAX : n * s;
  check_read_size(path_, name, n, element);
  return n;
}

bool H5Reader::rows_readable(const std::string& name, std::size_t rows) const {
  if (rows == 0) return true;
  (void)count(name, sizeof(double));  // a damaged shape is refused before any buffer
  hid_t d = open_numbers(file_, *this, name);
  hid_t sp = H5Dget_space(d);
  const int nd = H5Sget_simple_extent_ndims(sp);
  bool ok = true;  // a scalar is no series: nothing to check
  std::vector<hsize_t> dims(std::max(nd, 1), 0), chunk(std::max(nd, 1), 0);
  if (nd >= 1) H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  rows = std::min<std::size_t>(rows, dims[0]);  // a shorter series is refused by its reader, not here
  if (nd >= 1 && rows > 0) {
    const hid_t dcpl = H5Dget_create_plist(d);
    hsize_t first = 0;
    if (H5Pget_layout(dcpl) == H5D_CHUNKED && H5Pget_chunk(dcpl, nd, chunk.data()) == nd && chunk[0] > 0)
      first = (rows - 1) / chunk[0] * chunk[0];
    H5Pclose(dcpl);
    std::vector<hsize_t> start(nd, 0), span(dims);
    start[0] = first;
    span[0] = rows - first;
    std::size_t n = 1;
    for (auto c : span) n *= c;
    std::vector<double> buf(n);
    hid_t ms = H5Screate_simple(nd, span.data(), nullptr);
    H5Sselect_hyperslab(sp, H5S_SELECT_SET, start.data(), nullptr, span.data(), nullptr);
    ok = H5Dread(d, H5T_NATIVE_DOUBLE, ms, sp, H5P_DEFAULT, buf.data()) >= 0;
    H5Sclose(ms);
  }
  H5Sclose(sp);
  H5Dclose(d);
  return ok;
}

std::vector<double> H5Reader::real(const std::string& name) const {
  const std::size_t n = count(name, sizeof(double));
  hid_t d = open_numbers(file_, *this, name);
  std::vector<double> v(n);
  const herr_t s = n ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : 0;
  const bool numeric = is_numeric(d);
  H5Dclose(d);
  if (s < 0 && numeric) throw InputError(damaged(path_, name));
  if (s < 0) throw InputError(fmt::format("'{}': dataset '{}' is not numeric", path_.string(), name));
  return v;
}

std::vector<std::int64_t> H5Reader::integer(const std::string& name) const {
  const std::size_t n = count(name, sizeof(std::int64_t));
  hid_t d = open_numbers(file_, *this, name);
  std::vector<std::int64_t> v(n);
  const herr_t s = n ? H5Dread(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) : 0;
  const bool numeric = is_numeric(d);
  H5Dclose(d);
  if (s < 0 && numeric) throw InputError(damaged(path_, name));
  if (s < 0) throw InputError(fmt::format("'{}': dataset '{}' is not integer", path_.string(), name));
  return v;
}

std::string H5Reader::string(const std::string& name) const {
  hid_t d = open_dataset(file_, *this, name);
  try {
    // one string is read into one pointer: a dataset of more would have H5Dread write past it
    const hid_t sp = H5Dget_space(d);
    const hssize_t points = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    if (sp >= 0) H5Sclose(sp);
    if (points != 1)
      throw InputError(fmt::format("'{}': dataset '{}' holds {} values, one string is read", path_.string(), name,
                                   points));
    // a damaged heap or reference can hang libhdf5 or make it read outside its buffers
    // (h5_heap_check.hpp)
    const std::string what = "dataset '" + name + "'";
    if (!check_vlen_references(file_, d, path_, what)) check_heaps(what);
  } catch (...) {
    H5Dclose(d);
    throw;
  }
  hid_t t = utf8_string_type();
  char* p = nullptr;
  const herr_t s = H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
  std::string out = (s >= 0 && p) ? std::string(p) : std::string();
  if (s >= 0 && p) {
    hid_t sp = H5Dget_space(d);
    H5Dvlen_reclaim(t, sp, H5P_DEFAULT, &p);
    H5Sclose(sp);
  }
  H5Tclose(t);
  H5Dclose(d);
  if (s < 0) throw InputError(fmt::format("'{}': dataset '{}' is not a string", path_.string(), name));
  return out;
}

bool H5Reader::has_attr(const std::string& object, const std::string& name) const {
  hid_t o = readable(H5Oopen(file_, object.c_str(), H5P_DEFAULT), path_, object);
  const bool yes = H5Aexists(o, name.c_str()) > 0;
  H5Oclose(o);
  return yes;
}

std::string H5Reader::attr_string(const std::string& object, const std::string& name) const {
  hid_t o = readable(H5Oopen(file_, object.c_str(), H5P_DEFAULT), path_, object);
  if (H5Aexists(o, name.c_str()) <= 0) {
    H5Oclose(o);
    throw InputError(fmt::format("'{}': '{}' has no attribute '{}'", path_.string(), object, name));
  }
  hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
  const hid_t stored = H5Aget_type(a);
  const bool vlen = stored >= 0 && H5Tis_variable_str(stored) > 0;
  if (stored >= 0) H5Tclose(stored);
  // one string is read into one pointer: an attribute of more (a damaged dataspace) would have
  // H5Aread write past it
  const hid_t space = H5Aget_space(a);
  const hssize_t points = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
  if (space >= 0) H5Sclose(space);
  if (points != 1) {
    H5Aclose(a);
    H5Oclose(o);
    throw InputError(fmt::format("'{}': attribute '{}' of '{}' holds {} values, one string is read", path_.string(),
                                 name, object, points));
  }
  if (vlen) {
    try {  // a damaged heap or reference (h5_heap_check.hpp)
      const std::string what = fmt::format("attribute '{}' of '{}'", name, object);
      if (!check_vlen_references(file_, a, path_, what)) check_heaps(what);
    } catch (...) {
      H5Aclose(a);
      H5Oclose(o);
      throw;
    }
  }
  hid_t t = utf8_string_type();
  char* p = nullptr;
  const herr_t s = H5Aread(a, t, &p);
  std::string out = (s >= 0 && p) ? std::string(p) : std::string();
  if (s >= 0 && p) H5free_memory(p);
  H5Tclose(t);
  H5Aclose(a);
  H5Oclose(o);
  return out;
}

void H5Reader::check_heaps(const std::string& what) const {
  if (heaps_checked_) return;
  check_all_heaps(file_, path_, what);
  heaps_checked_ = true;
}

double H5Reader::attr_real(const std::string& object, const std::string& name) const {
  hid_t o = readable(H5Oopen(file_, object.c_str(), H5P_DEFAULT), path_, object);
  if (H5Aexists(o, name.c_str()) <= 0) {
    H5Oclose(o);
    throw InputError(fmt::format("'{}': '{}' has no attribute '{}'", path_.string(), object, name));
  }
  hid_t a = H5Aopen(o, name.c_str(), H5P_DEFAULT);
  const hid_t t = H5Aget_type(a), sp = H5Aget_space(a);
  const H5T_class_t c = H5Tget_class(t);
  const std::size_t size = H5Tget_size(t);
  const hssize_t points = H5Sget_simple_extent_npoints(sp);
  H5Tclose(t);
  H5Sclose(sp);
  // one number of 1 to 8 bytes (check_stored_size); anything else would overrun v or libhdf5
  if ((c == H5T_INTEGER || c == H5T_FLOAT) && (size == 0 || size > 8 || points != 1)) {
    H5Aclose(a);
    H5Oclose(o);
    throw InputError(fmt::format("'{}': attribute '{}' of '{}' is damaged: {} numbers of {} bytes, one of 1 to 8 "
                                 "bytes expected",
                                 path_.string(), name, object, points, size));
  }
  double v = 0;
  const herr_t s = H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  H5Oclose(o);
  if (s < 0) throw InputError(fmt::format("'{}': attribute '{}' is not numeric", path_.string(), name));
  return v;
}

}  // namespace lf
