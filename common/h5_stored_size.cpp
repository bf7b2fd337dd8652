// Stored sizes checked against what the shape and type need, before H5Dread (h5_stored_size.hpp).
#include "common/h5_stored_size.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <hdf5.h>

#include "common/error.hpp"

namespace lf {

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
