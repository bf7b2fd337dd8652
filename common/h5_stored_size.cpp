// Stored sizes checked against what the shape and type need, before H5Dread (h5_stored_size.hpp).
#include "common/h5_stored_size.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

#include "common/error.hpp"

namespace lf {
namespace {
// libhdf5 1.10.8's Fletcher32 filter reads its checksum from the last 4 bytes of a chunk
// without checking that the chunk has 4 (H5Z__filter_fletcher32: nbytes - 4 wraps), so a
// chunk record claiming 1 byte made H5Dread read far past the buffer (SIGSEGV; fuzz input
// tests/fuzz/regressions/h5/h5-fletcher32-short-chunk.h5). Every allocated chunk of a
// dataset whose pipeline runs Fletcher32 must therefore hold at least the checksum. The
// filter must also be the last one written (the first one read), as this program writes it:
// anywhere else its input is another filter's output, whose size no record states.
void check_chunks(hid_t d, hid_t dcpl, const std::filesystem::path& file, const std::string& name) {
  const int filters = H5Pget_nfilters(dcpl);
  int fletcher = -1;
  for (int i = 0; i < filters; ++i) {
    unsigned flags = 0;
    std::size_t nvalues = 0;
    unsigned config = 0;
    if (H5Pget_filter2(dcpl, static_cast<unsigned>(i), &flags, &nvalues, nullptr, 0, nullptr, &config) ==
        H5Z_FILTER_FLETCHER32)
      fletcher = i;
  }
  if (fletcher < 0) return;
  if (fletcher != filters - 1)
    throw InputError(fmt::format("'{}': dataset '{}' is damaged: its Fletcher32 checksum is filter {} of {}, not "
                                 "the last one written",
                                 file.string(), name, fletcher + 1, filters));
  const hid_t sp = H5Dget_space(d);
  const int nd = H5Sget_simple_extent_ndims(sp);
  std::vector<hsize_t> dims(std::max(nd, 1), 1), chunk(std::max(nd, 1), 1);
  if (nd > 0) H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
  H5Sclose(sp);
  if (nd <= 0 || H5Pget_chunk(dcpl, nd, chunk.data()) != nd) return;  // libhdf5 refuses the read itself
  double grid = 1;
  for (int k = 0; k < nd; ++k) {
    if (dims[k] == 0 || chunk[k] == 0) return;  // no chunk is read, or libhdf5 refuses the read
    grid *= std::ceil(static_cast<double>(dims[k]) / static_cast<double>(chunk[k]));
  }
  // this program's chunks hold thousands of values; a grid this fine is a damaged layout,
  // and walking it would take as long as a hang
  constexpr double kMaxChunks = 1 << 22;
  if (grid > kMaxChunks)
    throw InputError(fmt::format("'{}': dataset '{}' is damaged or not this program's: its shape and chunk size "
                                 "make {:.3g} chunks, more than {:.3g}",
                                 file.string(), name, grid, kMaxChunks));
  std::vector<hsize_t> at(nd, 0);
  // every chunk of the grid, in row-major order
  while (true) {
    unsigned mask = 0;
    haddr_t addr = HADDR_UNDEF;
    hsize_t bytes = 0;
    if (H5Dget_chunk_info_by_coord(d, at.data(), &mask, &addr, &bytes) >= 0 && addr != HADDR_UNDEF &&
        (mask & (1u << fletcher)) == 0 && bytes < 4) {
      std::string where;
      for (int k = 0; k < nd; ++k) where += (k ? ", " : "") + std::to_string(at[k]);
      throw InputError(fmt::format("'{}': dataset '{}' is damaged: its chunk at ({}) stores {} bytes, fewer than "
                                   "its 4-byte checksum",
                                   file.string(), name, where, bytes));
    }
    int k = nd - 1;
    for (; k >= 0; --k) {
      at[k] += chunk[k];
      if (at[k] < dims[k]) break;
      at[k] = 0;
    }
    if (k < 0) break;
  }
}
}  // namespace

void check_checksummed_chunks(std::int64_t dataset, const std::filesystem::path& file, const std::string& name) {
  const hid_t d = static_cast<hid_t>(dataset);
  const hid_t dcpl = H5Dget_create_plist(d);
  try {
    if (H5Pget_layout(dcpl) == H5D_CHUNKED) check_chunks(d, dcpl, file, name);
  } catch (...) {
    H5Pclose(dcpl);
    throw;
  }
  H5Pclose(dcpl);
}

void check_stored_size(std::int64_t dataset, const std::filesystem::path& file, const std::string& name) {
  const hid_t d = static_cast<hid_t>(dataset);
  const hid_t t = H5Dget_type(d);
  const H5T_class_t c = H5Tget_class(t);
  const std::size_t size = H5Tget_size(t);
  const bool fixed = c == H5T_INTEGER || c == H5T_FLOAT || (c == H5T_STRING && H5Tis_variable_str(t) == 0);
  H5Tclose(t);
  if ((c == H5T_INTEGER || c == H5T_FLOAT) && (size == 0 || size > 8))
    throw InputError(fmt::format("'{}': dataset '{}' stores numbers of {} bytes each; 1 to 8 are read (a damaged "
                                 "file, or extended precision)",
                                 file.string(), name, size));
  if (!fixed) return;
  const hid_t dcpl = H5Dget_create_plist(d);
  const H5D_layout_t layout = H5Pget_layout(dcpl);
  H5Pclose(dcpl);
  const bool placed = layout == H5D_COMPACT || (layout == H5D_CONTIGUOUS && H5Dget_offset(d) != HADDR_UNDEF);
  if (!placed) return;  // chunked (each chunk is checked by its filters) or never written (fill values)
  const hid_t sp = H5Dget_space(d);
  const hssize_t points = H5Sget_simple_extent_npoints(sp);
  H5Sclose(sp);
  const double need = static_cast<double>(std::max<hssize_t>(points, 0)) * static_cast<double>(size);
  const double stored = static_cast<double>(H5Dget_storage_size(d));
  if (stored < need)
    throw InputError(fmt::format("'{}': dataset '{}' is damaged: its shape needs {:.0f} bytes, it stores {:.0f}",
                                 file.string(), name, need, stored));
}

}  // namespace lf
