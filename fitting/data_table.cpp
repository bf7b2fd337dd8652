#include "fitting/data_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "common/error.hpp"
#include "common/h5.hpp"

#include <hdf5.h>

namespace lf::fitting {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  std::string t = s.substr(b, e - b + 1);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// strtod accepting the whole cell; "nan"/"inf" are parsed (and later rejected by the
// users of the column that need finite numbers, with a message naming the row).
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// A 1-D string dataset (fixed or variable length) as text; nullopt if `name` is not one.
// H5Reader reads single strings only, so the sweep summary's `boundary` column is read here.
std::optional<std::vector<std::string>> read_string_column(const std::filesystem::path& path,
                                                           const std::string& name) {
  std::optional<std::vector<std::string>> out;
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0) {
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    if (d >= 0) {
      const hid_t t = H5Dget_type(d);
      const hid_t sp = H5Dget_space(d);
      hsize_t n = 0;
      if (H5Tget_class(t) == H5T_STRING && H5Sget_simple_extent_ndims(sp) == 1) {
        H5Sget_simple_extent_dims(sp, &n, nullptr);
        std::vector<std::string> v(n);
        if (H5Tis_variable_str(t) > 0) {
          std::vector<char*> buf(n, nullptr);
          const hid_t mt = H5Tcopy(H5T_C_S1);
          H5Tset_size(mt, H5T_VARIABLE);
          H5Tset_cset(mt, H5Tget_cset(t));  // h5py writes UTF-8: no ASCII<->UTF-8 conversion
          if (n == 0 || H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0) {
            for (hsize_t i = 0; i < n; ++i) v[i] = buf[i] ? buf[i] : "";
            if (n) H5Dvlen_reclaim(mt, sp, H5P_DEFAULT, buf.data());
            out = std::move(v);
          }
          H5Tclose(mt);
        } else {
          const std::size_t w = H5Tget_size(t);
          std::vector<char> buf(n * w + 1, '\0');
          const hid_t mt = H5Tcopy(H5T_C_S1);
          H5Tset_size(mt, w);
          H5Tset_cset(mt, H5Tget_cset(t));
          H5Tset_strpad(mt, H5T_STR_NULLPAD);  // NULLTERM would drop a full-width last char
          if (n == 0 || H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0) {
            for (hsize_t i = 0; i < n; ++i) {
              std::string e(buf.data() + i * w, w);
              v[i] = e.substr(0, e.find('\0'));
              while (!v[i].empty() && v[i].back() == ' ') v[i].pop_back();
            }
            out = std::move(v);
          }
          H5Tclose(mt);
        }
      }
      H5Sclose(sp);
      H5Tclose(t);
      H5Dclose(d);
    }
    H5Fclose(f);
  }
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  return out;
}

bool is_hdf5(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

}  // namespace

const std::vector<std::string>& sweep_summary_columns() {
  static const std::vector<std::string> cols = {
      "omega", "eps",   "seed",       "C_mean", "C_err",  "C_star",       "C_star_err",
      "tau_v", "tau_v_err", "k_c",    "k_c_err", "S_m",   "S_m_err",      "A_c_mean",
      "A_c_err", "wall_seconds", "events", "A", "A_err"};
  return cols;
}

DataTable DataTable::load(const std::filesystem::path& path) {
  if (std::error_code ec; !std::filesystem::exists(path, ec))
    throw InputError("data file '" + path.string() + "' does not exist");
  if (is_hdf5(path)) return from_hdf5(path);
  std::ifstream f(path);
  if (!f) throw InputError("cannot read data file '" + path.string() + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return from_csv_text(ss.str(), path.string());
}

DataTable DataTable::from_csv_text(const std::string& text, const std::string& origin) {
  DataTable t;
  t.origin_ = origin;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> cells;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    auto parts = split_csv(s);
    if (header.empty()) {
      header = parts;
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i].empty())
          throw InputError(origin + ": empty name for column " + std::to_string(i + 1) +
                           " in the header");
        for (std::size_t j = 0; j < i; ++j)
          if (header[j] == header[i])
            throw InputError(origin + ": column '" + header[i] + "' appears twice in the header");
      }
      cells.resize(header.size());
      continue;
    }
    if (parts.size() != header.size())
      throw InputError(origin + ":" + std::to_string(lineno) + ": " +
                       std::to_string(parts.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    for (std::size_t i = 0; i < parts.size(); ++i) cells[i].push_back(parts[i]);
  }
  if (header.empty()) throw InputError(origin + ": no header line (and no data)");
  t.rows_ = cells.empty() ? 0 : cells[0].size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::vector<double> v(t.rows_);
    bool numeric = true;
    for (std::size_t r = 0; r < t.rows_ && numeric; ++r) {
      if (cells[i][r].empty()) {
        v[r] = std::numeric_limits<double>::quiet_NaN();
      } else if (!parse_number(cells[i][r], v[r])) {
        numeric = false;
      }
    }
    t.order_.push_back(header[i]);
    if (numeric)
      t.num_[header[i]] = std::move(v);
    else
      t.txt_[header[i]] = std::move(cells[i]);
  }
  return t;
}

DataTable DataTable::from_hdf5(const std::filesystem::path& path,
                               const std::vector<std::string>& extra) {
  H5Reader h(path);
  DataTable t;
  t.origin_ = path.string();
  std::vector<std::string> want = sweep_summary_columns();
  want.insert(want.end(), extra.begin(), extra.end());
  bool first = true;
  for (const auto& name : want) {
    if (t.num_.count(name) || !h.exists(name)) continue;
    const auto shape = h.shape(name);
    if (shape.size() != 1) continue;  // a scalar or a matrix is not a column
    std::vector<double> v;
    try {
      v = h.real(name);
    } catch (const InputError&) {
      continue;  // not numeric (e.g. a string dataset)
    }
    if (first) {
      t.rows_ = v.size();
      first = false;
    } else if (v.size() != t.rows_) {
      throw InputError(path.string() + ": dataset '" + name + "' has " +
                       std::to_string(v.size()) + " rows, the others " +
                       std::to_string(t.rows_));
    }
    t.order_.push_back(name);
    t.num_[name] = std::move(v);
  }
  // Text columns (the boundary condition of each sweep point).
  for (const std::string name : {"boundary"}) {
    if (t.num_.count(name) || !h.exists(name)) continue;
    auto v = read_string_column(path, name);
    if (!v) continue;
    if (!first && v->size() != t.rows_)
      throw InputError(path.string() + ": dataset '" + name + "' has " + std::to_string(v->size()) +
                       " rows, the others " + std::to_string(t.rows_));
    if (first) t.rows_ = v->size(), first = false;
    t.order_.push_back(name);
    t.txt_[name] = std::move(*v);
  }
  return t;
}

bool DataTable::has(const std::string& name) const { return num_.count(name) > 0; }
bool DataTable::has_text(const std::string& name) const { return txt_.count(name) > 0; }

const std::vector<double>& DataTable::col(const std::string& name) const {
  auto it = num_.find(name);
  if (it != num_.end()) return it->second;
  if (txt_.count(name))
    throw InputError(origin_ + ": column '" + name + "' is not numeric");
  std::string have;
  for (const auto& n : order_) have += (have.empty() ? "" : ", ") + n;
  throw InputError(origin_ + ": no column '" + name + "' (columns: " + have + ")");
}

const std::vector<std::string>& DataTable::text(const std::string& name) const {
  auto it = txt_.find(name);
  if (it == txt_.end()) throw InputError(origin_ + ": no text column '" + name + "'");
  return it->second;
}

std::string DataTable::first_of(const std::vector<std::string>& names) const {
  for (const auto& n : names)
    if (has(n)) return n;
  return "";
}

std::vector<std::string> DataTable::names() const { return order_; }

DataTable DataTable::where(const std::string& name, const std::string& value) const {
  const auto& key = text(name);
  DataTable t;
  t.origin_ = origin_ + " [" + name + "=" + value + "]";
  t.order_ = order_;
  std::vector<std::size_t> keep;
  for (std::size_t r = 0; r < rows_; ++r)
    if (key[r] == value) keep.push_back(r);
  t.rows_ = keep.size();
  for (const auto& [n, v] : num_) {
    auto& out = t.num_[n];
    for (auto r : keep) out.push_back(v[r]);
  }
  for (const auto& [n, v] : txt_) {
    auto& out = t.txt_[n];
    for (auto r : keep) out.push_back(v[r]);
  }
  return t;
}

std::vector<double> DataTable::col_or_nan(const std::string& name) const {
  if (has(name)) return num_.at(name);
  return std::vector<double>(rows_, std::numeric_limits<double>::quiet_NaN());
}

void DataTable::add(const std::string& name, std::vector<double> v) {
  if (order_.empty()) rows_ = v.size();
  if (v.size() != rows_) throw InputError("DataTable::add: column '" + name + "' has wrong length");
  if (!num_.count(name)) order_.push_back(name);
  num_[name] = std::move(v);
}

}  // namespace lf::fitting
