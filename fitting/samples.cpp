#include "fitting/samples.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "fitting/data_table.hpp"

namespace lf::fitting {

SampleSpec parse_sample_spec(const std::string& spec) {
  // Split at the last ':' whose left part is an existing file (paths may contain ':').
  for (auto pos = spec.rfind(':'); pos != std::string::npos && pos > 0;
       pos = spec.rfind(':', pos - 1)) {
    const std::string f = spec.substr(0, pos);
    if (std::error_code ec; std::filesystem::is_regular_file(f, ec)) return {f, spec.substr(pos + 1)};
    if (pos == 0) break;
  }
  if (std::error_code ec; std::filesystem::is_regular_file(spec, ec)) return {spec, ""};  // a name too long is no file
  throw InputError("samples '" + spec + "': no such file (expected FILE.h5:DATASET or "
                   "FILE.csv[:COLUMN])");
}

std::vector<double> load_samples(const SampleSpec& s) {
  std::ifstream f(s.file, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  const bool h5 = f.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
  if (h5) {
    if (s.dataset.empty())
      throw InputError("samples '" + s.file + "': an HDF5 file needs a dataset: FILE.h5:DATASET");
    H5Reader r(s.file);
    // "RE,IM": the modulus of a complex series stored as two datasets (the SH solver's
    // a_re, a_im).
    const auto comma = s.dataset.find(',');
    const std::string re = s.dataset.substr(0, comma);
    const std::string im = comma == std::string::npos ? "" : s.dataset.substr(comma + 1);
    for (const auto& n : {re, im})
      if (!n.empty() && !r.exists(n))
        throw InputError("samples '" + s.file + "': no dataset '" + n + "'");
    auto v = r.real(re);
    if (!im.empty()) {
      const auto w = r.real(im);
      if (w.size() != v.size())
        throw InputError("samples '" + s.file + "': '" + re + "' and '" + im +
                         "' differ in length");
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::hypot(v[i], w[i]);
    }
    return v;
  }
  const DataTable t = DataTable::load(s.file);
  if (!s.dataset.empty()) return t.col(s.dataset);
  const std::string c = t.first_of({"A_c", "a_abs", "r", "A"});
  if (!c.empty()) return t.col(c);
  std::vector<std::string> numeric;
  for (const auto& n : t.names())
    if (t.has(n)) numeric.push_back(n);
  if (numeric.size() == 1) return t.col(numeric[0]);
  throw InputError("samples '" + s.file + "': name the column (FILE.csv:COLUMN); none of A_c, "
                   "a_abs, r, A is present");
}

}  // namespace lf::fitting
