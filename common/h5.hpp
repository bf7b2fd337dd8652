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
//
// Every array is stored chunked with shuffle + deflate and the Fletcher32 checksum, so a
// damaged chunk fails to read (H5Reader names the dataset) instead of reading as values.
//
// H5Mode::Create and H5Mode::Update keep one file (a run file) open across its checkpoints;
// Create writes *.partial until publish(), Update writes the file itself: dataset()/scale() of an existing name with the same shape overwrite it in
// place, and append()/append_scale() extend series along their first, unlimited axis,
// so a checkpoint writes only what changed since the last one.
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace lf {

// How the values are stored on disk (memory is always double or int64).
enum class H5Store { F64, F32, I64 };
enum class H5Mode {
  Replace,  // write DIR/NAME.partial, rename on commit()
  Create,   // write DIR/NAME.partial and keep it open for updates; publish() (or commit())
            // renames it to DIR/NAME once it holds something whole, so a process killed
            // before that leaves no DIR/NAME that cannot be read
  Update,   // open an existing file read-write (Create if it does not exist)
};

class H5Writer {
 public:
  explicit H5Writer(std::filesystem::path final_path, H5Mode mode = H5Mode::Replace);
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
               const std::string& description, H5Store store = H5Store::F64);
  void dataset(const std::string& name, const std::vector<std::int64_t>& data,
               const std::vector<std::string>& dims, const std::string& units,
               const std::string& description);

  // Series along an unlimited first axis. append_scale() extends the coordinate `name`
  // (created on first use); append() extends a dataset whose first dimension is such a
  // scale by data.size() / (product of the other dimensions) rows.
  void append_scale(const std::string& name, const std::vector<double>& values,
                    const std::string& units, const std::string& description);
  void append(const std::string& name, const std::vector<double>& data,
              const std::vector<std::string>& dims, const std::string& units,
              const std::string& description, H5Store store = H5Store::F64);
  // Every dataset with an unlimited first axis and its current length.
  std::vector<std::pair<std::string, std::size_t>> series_lengths() const;
  void truncate(const std::string& name, std::size_t rows);  // shrink a series

  bool exists(const std::string& path) const;
  void remove(const std::string& path);                        // unlink an object
  void move(const std::string& from, const std::string& to);   // rename an object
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
  // Make room for `bytes` more at the end of the file before writing them (allocated on
  // disk, so the writes that follow cannot fail for want of space or by a file-size
  // limit: a failed write in place would leave an unreadable file). Throws RunError,
  // naming the file, when there is no such room; nothing is written then. The next
  // flush() gives back what was not used.
  void reserve(std::uint64_t bytes);
  void flush();
  // Close and atomically rename *.partial to the final name (Replace, and Create when not
  // published yet).
  void commit();
  // Create: flush, then rename *.partial to the final name, with the file kept open (the
  // writes that follow go to the same file). Does nothing once done, or in Update mode.
  void publish();

  const std::filesystem::path& path() const { return final_; }
  // where the bytes are now: *.partial until commit() or publish(), then the final name
  const std::filesystem::path& partial_path() const { return partial_; }

 private:
  std::size_t dim_size(const std::string& dim_path) const;
  void attach(std::int64_t dset, const std::vector<std::string>& dims, const std::string& name);
  // In Update mode: true when `path` exists with this shape (then it is overwritten in
  // place); an existing object of another shape is unlinked first.
  bool reuse(const std::string& path, const std::vector<std::size_t>& shape);
  std::filesystem::path final_, partial_;
  H5Mode mode_ = H5Mode::Replace;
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
  // The number of values of a dataset, after checking that reading it whole (element bytes
  // each) fits the limit for one read; throws InputError naming the shape's bytes otherwise.
  std::size_t count(const std::string& dataset, std::size_t element) const;
  // Whether the first `rows` rows of a series read back, checked in the one chunk that can
  // have been rewritten since they were: the chunk holding row rows - 1 (its Fletcher32
  // checksum and its decoding). A chunked series is only ever appended to, so the chunks
  // before it were last written before those rows were complete.
  bool rows_readable(const std::string& dataset, std::size_t rows) const;

 private:
  // Walks every global heap collection of the file once (check_all_heaps in
  // h5_heap_check.hpp) before a variable-length read whose references cannot be located.
  void check_heaps(const std::string& what) const;
  std::filesystem::path path_;
  std::int64_t file_ = -1;
  mutable bool heaps_checked_ = false;
  // datasets the probe (h5_probe.hpp) found with chunk records libhdf5 must not read -> message
  std::map<std::string, std::string> refused_;
  mutable std::set<std::string> chunks_checked_;  // datasets whose chunk records were looked up

 public:
  // Looks up the chunk records of an open dataset (check_checksummed_chunks), once per dataset.
  void check_chunks_once(std::int64_t dataset, const std::string& name) const;

 public:
  // The probe's message for a dataset it refused ("" if none); `name` with or without its "/".
  std::string refused(const std::string& name) const;
};

}  // namespace lf
