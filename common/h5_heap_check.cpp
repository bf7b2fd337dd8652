// Walks the global heap collections behind a variable-length dataset, from the file's own
// bytes, as libhdf5's H5HG__cache_heap_deserialize would, but refusing where it would loop
// or overrun (h5_heap_check.hpp). Layouts are those of the HDF5 file format specification,
// version 2 to 3, section III.E "Global Heap" and the variable-length datatype's on-disk form
// (sequence length, 4 bytes; collection address; object index, 4 bytes).
#include "common/h5_heap_check.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

#include "common/error.hpp"

namespace lf {

namespace {

std::uint64_t le(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

bool read_at(std::ifstream& in, std::uint64_t offset, std::size_t n, std::vector<unsigned char>& buf) {
  buf.resize(n);
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
  return static_cast<std::size_t>(in.gcount()) == n;
}

// The sizes of the objects of one collection, by index; throws where the walk fails. With
// hang_only, only where libhdf5's walk would not advance (it gives up quietly otherwise).
std::map<std::uint64_t, std::uint64_t> walk_collection(std::ifstream& in, std::uint64_t at, std::uint64_t file_size,
                                                        const std::string& where, bool hang_only = false) {
  constexpr std::uint64_t header = 16, object_header = 16;
  std::vector<unsigned char> b;
  if (at + header > file_size || !read_at(in, at, header, b))
    throw InputError(fmt::format("{}: its global heap collection at byte {} lies outside the file", where, at));
  if (std::memcmp(b.data(), "GCOL", 4) != 0)
    throw InputError(fmt::format("{}: no global heap collection at byte {}", where, at));
  const std::uint64_t size = le(b.data() + 8, 8);
  if (hang_only && (size < header || size > file_size - at)) return {};
  if (size < header || size > file_size - at)
    throw InputError(fmt::format("{}: the global heap collection at byte {} claims {} bytes, which the file ({} bytes) "
                                 "does not hold",
                                 where, at, size, file_size));
  if (!read_at(in, at, size, b))
    throw InputError(fmt::format("{}: the global heap collection at byte {} cannot be read", where, at));
  std::map<std::uint64_t, std::uint64_t> objects;
  std::uint64_t p = header;
  while (p < size) {
    if (p + object_header > size) break;  // a tail too small for a header: free space
    const std::uint64_t idx = le(b.data() + p, 2), bytes = le(b.data() + p + 8, 8);
    // libhdf5 steps by the free-space object's size as stored (it counts its header), and by
    // header + data rounded up to 8 bytes for the others
    const std::uint64_t need = idx == 0 ? bytes : object_header + ((bytes + 7) / 8) * 8;
    if (hang_only && need != 0 && (bytes > size || need > size - p)) return {};
    if (need == 0 || bytes > size || need > size - p)  // (bytes > size also guards the rounding's overflow)
      throw InputError(fmt::format("{}: object {} of the global heap collection at byte {} (offset {}) has size {}, "
                                   "which {} its collection of {} bytes",
                                   where, idx, at, p, bytes, need == 0 ? "cannot step through" : "runs past", size));
    if (idx > 0) objects[idx] = bytes;
    p += need;
  }
  return objects;
}

}  // namespace

void check_all_heaps(std::int64_t file, const std::filesystem::path& path, const std::string& what) {
  hsize_t file_size = 0;
  if (H5Fget_filesize(static_cast<hid_t>(file), &file_size) < 0) return;
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  const std::string where = fmt::format("'{}': {} cannot be read safely, the file is damaged", path.string(), what);
  // one pass in blocks; a header may straddle two blocks, hence the overlap
  constexpr std::size_t block = std::size_t{1} << 22, overlap = 7;
  static const unsigned char signature[5] = {'G', 'C', 'O', 'L', 1};
  std::vector<unsigned char> buf;
  std::vector<std::uint64_t> found;
  for (std::uint64_t start = 0; start < file_size; start += block) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(block + overlap, file_size - start));
    if (!read_at(in, start, n, buf)) return;
    const unsigned char* b = buf.data();
    for (const unsigned char* p = b; (p = static_cast<const unsigned char*>(std::memchr(p, 'G', n - (p - b)))) != nullptr;
         ++p) {
      const std::size_t at = static_cast<std::size_t>(p - b);
      if (at >= block) break;  // the overlap's own match is the next block's
      if (at + sizeof signature <= n && std::memcmp(p, signature, sizeof signature) == 0) found.push_back(start + at);
    }
  }
  std::vector<unsigned char> header;
  for (const std::uint64_t at : found) {
    const bool reserved_zero = read_at(in, at, 8, header) && header[5] == 0 && header[6] == 0 && header[7] == 0;
    (void)walk_collection(in, at, file_size, where, !reserved_zero);
  }
}

namespace {

// The tag of the opaque type that the stored references are read into; no other type has it,
// so the conversion below is never chosen for another read.
constexpr const char* kRawTag = "leidenfrost: stored variable-length references";

// A conversion from a variable-length string as stored (length, collection address, object
// index) to an opaque type of the same size: the stored bytes, unchanged. libhdf5 copies the
// stored form into its conversion buffer and converts in place, so there is nothing to do.
// It declines every other pair, including the in-memory form of a string (a pointer, of
// another size), so libhdf5 never dereferences a reference on this path.
herr_t raw_references(hid_t src, hid_t dst, H5T_cdata_t* cdata, std::size_t, std::size_t, std::size_t, void*, void*,
                      hid_t) {
  if (cdata->command != H5T_CONV_INIT) return 0;
  if (H5Tis_variable_str(src) <= 0 || H5Tget_class(dst) != H5T_OPAQUE || H5Tget_size(src) != H5Tget_size(dst))
    return -1;
  char* tag = H5Tget_tag(dst);
  const bool ours = tag != nullptr && std::strcmp(tag, kRawTag) == 0;
  if (tag != nullptr) H5free_memory(tag);
  if (!ours) return -1;
  cdata->need_bkg = H5T_BKG_NO;
  return 0;
}

hid_t raw_reference_type(std::size_t bytes) {
  const hid_t t = H5Tcreate(H5T_OPAQUE, bytes);
  if (t >= 0) H5Tset_tag(t, kRawTag);
  return t;
}

bool register_raw_references() {
  static const bool ok = [] {
    const hid_t src = H5Tcopy(H5T_C_S1);
    H5Tset_size(src, H5T_VARIABLE);
    const hid_t dst = raw_reference_type(16);
    const bool r = H5Tregister(H5T_PERS_SOFT, "leidenfrost_raw_vlen_references", src, dst, raw_references) >= 0;
    H5Tclose(dst);
    H5Tclose(src);
    return r;
  }();
  return ok;
}

}  // namespace

bool check_vlen_references(std::int64_t file, std::int64_t object, const std::filesystem::path& path,
                           const std::string& what) {
  const hid_t o = static_cast<hid_t>(object);
  const bool attribute = H5Iget_type(o) == H5I_ATTR;
  if (!attribute && H5Iget_type(o) != H5I_DATASET) return false;
  const hid_t type = attribute ? H5Aget_type(o) : H5Dget_type(o);
  const bool vlen_string = type >= 0 && H5Tis_variable_str(type) > 0;
  if (type >= 0) H5Tclose(type);
  if (!vlen_string) return true;  // fixed-length strings hold their bytes in place
  const hid_t fcpl = H5Fget_create_plist(static_cast<hid_t>(file));
  if (fcpl < 0) return false;
  std::size_t sizeof_addr = 0, sizeof_size = 0;
  hsize_t userblock = 0;
  const bool sized = H5Pget_sizes(fcpl, &sizeof_addr, &sizeof_size) >= 0 && H5Pget_userblock(fcpl, &userblock) >= 0;
  H5Pclose(fcpl);
  if (!sized || sizeof_addr != 8 || sizeof_size != 8) return false;
  hsize_t file_size = 0;
  if (H5Fget_filesize(static_cast<hid_t>(file), &file_size) < 0) return false;

  const hid_t sp = attribute ? H5Aget_space(o) : H5Dget_space(o);
  const hssize_t points = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
  if (sp >= 0) H5Sclose(sp);
  constexpr std::uint64_t element = 16;  // length, collection address, index
  constexpr hssize_t kMaxPoints = hssize_t{1} << 22;  // 64 MiB of references; more: the whole-file walk
  if (points <= 0) return points == 0;
  if (points > kMaxPoints) return false;
  const std::string where = fmt::format("'{}': {} is damaged", path.string(), what);
  const auto n = static_cast<std::uint64_t>(points);
  if (!attribute) {
    // a stored block shorter than its shape is read past its end (as numbers are,
    // h5_stored_size.hpp); a chunked dataset's chunks are checked by their filters
    const hid_t dcpl = H5Dget_create_plist(o);
    const H5D_layout_t layout = dcpl >= 0 ? H5Pget_layout(dcpl) : H5D_LAYOUT_ERROR;
    if (dcpl >= 0) H5Pclose(dcpl);
    const bool placed = layout == H5D_COMPACT || (layout == H5D_CONTIGUOUS && H5Dget_offset(o) != HADDR_UNDEF);
    if (placed && H5Dget_storage_size(o) < n * element)
      throw InputError(fmt::format("{}: its shape needs {} bytes of references, it stores {}", where, n * element,
                                   H5Dget_storage_size(o)));
    if (!placed && layout != H5D_CHUNKED) return true;  // never written: fill values, no reference
  }
  if (!register_raw_references()) return false;
  std::vector<unsigned char> refs(n * element);
  const hid_t raw = raw_reference_type(element);
  herr_t s = -1;
  H5E_BEGIN_TRY {
    s = attribute ? H5Aread(o, raw, refs.data()) : H5Dread(o, raw, H5S_ALL, H5S_ALL, H5P_DEFAULT, refs.data());
  }
  H5E_END_TRY;
  H5Tclose(raw);
  if (s < 0) return false;

  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::map<std::uint64_t, std::map<std::uint64_t, std::uint64_t>> collections;
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned char* r = refs.data() + i * element;
    const std::uint64_t length = le(r, 4), addr = le(r + 4, 8), idx = le(r + 12, 4);
    if (length == 0) continue;  // an empty string: libhdf5 does not visit the heap
    if (addr > file_size)
      throw InputError(fmt::format("{}: element {} refers to a global heap collection at byte {}, past the file's "
                                   "end ({} bytes)",
                                   where, i, addr, file_size));
    const std::uint64_t at = addr + userblock;
    auto c = collections.find(at);
    if (c == collections.end()) c = collections.emplace(at, walk_collection(in, at, file_size, where)).first;
    // libhdf5 indexes its table of the collection's objects with the stored index unchecked
    // (H5HG_read): an index past the table reads whatever memory follows it
    // (tests/fuzz/regressions/h5/h5-vlen-attribute-index.h5)
    const auto found = c->second.find(idx);
    if (found == c->second.end())
      throw InputError(fmt::format("{}: element {} refers to object {} of the global heap collection at byte {}, "
                                   "which does not exist",
                                   where, i, idx, at));
    if (found->second < length)
      throw InputError(fmt::format("{}: element {} claims {} bytes from object {} at byte {}, which holds {}", where, i,
                                   length, idx, at, found->second));
  }
  return true;
}

}  // namespace lf
