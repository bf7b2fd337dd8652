#pragma once
// HDF5 output that h5py and xarray (engine h5netcdf) open with named axes.
//
//   H5Writer out("DIR/RUN.h5");          // writes DIR/RUN.h5.partial
//   out.scale("r", r, "1", "radius |a|");                  // a dimension scale (coordinate)
//   out.dataset("P_s", P, {"r"}, "1", "stationary density");  // attached to scale r
//   out.attr("/", "seed", 42);
//   out.commit();                         // close, then rename to DIR/RUN.h5
//
// A writer destroyed without commit() (an exception, SIGINT) closes the file and leaves it
// as *.partial, so nothing half-written ever looks complete. Every dataset carries the
// attributes `units` and `description` (and `long_name`, which xarray shows).
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace lf {

class H5Writer {
 public:
  explicit H5Writer(std::filesystem::path final_path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // 1-D coordinate: a dimension scale named `name` (also usable as a netCDF dimension).
  void scale(const std::string& name, const std::vector<double>& values, const std::string& units,
             const std::string& description);
  // A dimension without coordinate values (e.g. "sample"): netCDF-style phony scale.
  void dimension(const std::string& name, std::size_t size);

  // Row-major data of shape given by the sizes of `dims` (each a scale or dimension made
  // above, in the same group path). For a scalar pass dims = {}.
  void dataset(const std::string& name, const std::vector<double>& data,
               const std::vector<std::string>& dims, const std::string& units,
               const std::string& description);
  void dataset(const std::string& name, const std::vector<std::int64_t>& data,
               const std::vector<std::string>& dims, const std::string& units,
               const std::string& description);
  void string_dataset(const std::string& name, const std::string& text,
                      const std::string& description);
  // A 1-D column of text (variable-length UTF-8 strings) over dimension `dim` (h5_text.cpp).
  void text_dataset(const std::string& name, const std::vector<std::string>& values, const std::string& dim,
                    const std::string& description);
  // The path of a dataset of at least kShareMin doubles that dataset() wrote earlier in
  // this file with exactly these values (read back and compared), or "" if none. Run files
  // use it for their checkpoint, whose observer series are the output series: the
  // checkpoint then names the output dataset instead of storing the values twice.
  std::string written_as(const std::vector<double>& data) const;
  static constexpr std::size_t kShareMin = 4096;

  // Attributes on a group or dataset ("/" for the root).
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, std::int64_t value);

  void group(const std::string& path);  // creates intermediate groups
  void flush();
  // Close and atomically rename *.partial to the final name.
  void commit();

  const std::filesystem::path& path() const { return final_; }
  const std::filesystem::path& partial_path() const { return partial_; }

 private:
  std::size_t dim_size(const std::string& dim_path) const;
  void attach(std::int64_t dset, const std::vector<std::string>& dims, const std::string& name);
  std::filesystem::path final_, partial_;
  std::int64_t file_ = -1;
  bool committed_ = false;
  std::unordered_multimap<std::size_t, std::string> written_;  // content hash -> dataset
};

class H5Reader {
 public:
  explicit H5Reader(const std::filesystem::path& path);  // throws InputError if unreadable
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool exists(const std::string& path) const;
  std::vector<double> real(const std::string& dataset) const;  // flattened, row-major
  std::vector<std::int64_t> integer(const std::string& dataset) const;
  std::vector<std::size_t> shape(const std::string& dataset) const;
  std::string string(const std::string& dataset) const;
  // A 1-D text column, variable- or fixed-length strings (h5_text.cpp); throws InputError
  // when the dataset is not one.
  std::vector<std::string> text(const std::string& dataset) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  double attr_real(const std::string& object, const std::string& name) const;
  bool has_attr(const std::string& object, const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::int64_t file_ = -1;
};

}  // namespace lf
