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

bool check_vlen_heap(std::int64_t file, std::int64_t dataset, const std::filesystem::path& path,
                     const std::string& name) {
  const hid_t d = static_cast<hid_t>(dataset);
  const hid_t type = H5Dget_type(d);
  const bool vlen_string = type >= 0 && H5Tis_variable_str(type) > 0;
  if (type >= 0) H5Tclose(type);
  if (!vlen_string) return true;  // fixed-length strings hold their bytes in place
  const haddr_t offset = H5Dget_offset(d);
  if (offset == HADDR_UNDEF) return false;  // chunked, compact or not yet written
  const hid_t fcpl = H5Fget_create_plist(static_cast<hid_t>(file));
  if (fcpl < 0) return false;
  std::size_t sizeof_addr = 0, sizeof_size = 0;
  hsize_t userblock = 0;
  const bool sized = H5Pget_sizes(fcpl, &sizeof_addr, &sizeof_size) >= 0 && H5Pget_userblock(fcpl, &userblock) >= 0;
  H5Pclose(fcpl);
  if (!sized || sizeof_addr != 8 || sizeof_size != 8) return false;
  hsize_t file_size = 0;
  if (H5Fget_filesize(static_cast<hid_t>(file), &file_size) < 0) return false;

  const hid_t sp = H5Dget_space(d);
  const hssize_t points = H5Sget_simple_extent_npoints(sp);
  H5Sclose(sp);
  constexpr std::uint64_t element = 16;  // length, collection address, index
  const std::uint64_t stored = H5Dget_storage_size(d);
  const std::uint64_t n = std::min<std::uint64_t>(points > 0 ? static_cast<std::uint64_t>(points) : 0, stored / element);
  if (n == 0 || offset + n * element > file_size) return true;  // libhdf5 refuses those itself

  const std::string where = fmt::format("'{}': dataset '{}' is damaged", path.string(), name);
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> refs;
  if (!in || !read_at(in, offset, n * element, refs)) return false;
  std::map<std::uint64_t, std::map<std::uint64_t, std::uint64_t>> collections;
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned char* r = refs.data() + i * element;
    const std::uint64_t length = le(r, 4), addr = le(r + 4, 8), idx = le(r + 12, 4);
    if (length == 0) continue;  // an empty string: libhdf5 does not visit the heap
    const std::uint64_t at = addr + userblock;
    auto c = collections.find(at);
    if (c == collections.end()) c = collections.emplace(at, walk_collection(in, at, file_size, where)).first;
    const auto o = c->second.find(idx);
    if (o == c->second.end())
      throw InputError(fmt::format("{}: element {} refers to object {} of the global heap collection at byte {}, "
                                   "which does not exist",
                                   where, i, idx, at));
    if (o->second < length)
      throw InputError(fmt::format("{}: element {} claims {} bytes from object {} at byte {}, which holds {}", where, i,
                                   length, idx, at, o->second));
  }
  return true;
}

}  // namespace lf
