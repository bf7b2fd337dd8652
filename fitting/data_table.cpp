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
#include "common/summary_columns.hpp"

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

// The names of the root group's datasets, in name order. One pass of H5Literate in the
// index's native order: H5Lget_name_by_idx would rebuild the group's whole link table for
// each index (quadratic), and on a damaged dense link table its release frees garbage inside
// libhdf5 1.10 (the h5 fuzz target, issue 17); nor is a damaged link count trusted as a bound.
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

std::vector<std::string> root_datasets(const std::filesystem::path& path) {
  std::vector<std::string> links, names;
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0) {
    hsize_t at = 0;
    H5Literate(f, H5_INDEX_NAME, H5_ITER_NATIVE, &at, collect_link, &links);
    std::sort(links.begin(), links.end());
    for (const auto& l : links) {
      H5O_info_t oi;
      if (H5Oget_info_by_name2(f, l.c_str(), &oi, H5O_INFO_BASIC, H5P_DEFAULT) >= 0 && oi.type == H5O_TYPE_DATASET)
        names.push_back(l);
    }
    H5Fclose(f);
  }
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  return names;
}

bool is_hdf5(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

}  // namespace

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

DataTable DataTable::from_hdf5(const std::filesystem::path& path) {
  H5Reader h(path);
  DataTable t;
  t.origin_ = path.string();
  // The rows: the "point" dimension of a sweep summary, else the first 1-D dataset's length.
  const auto names = root_datasets(path);
  bool sized = false;
  if (h.exists("point") && h.shape("point").size() == 1) {
    t.rows_ = h.shape("point")[0];
    sized = true;
  }
  // Registry columns first, in the registry's order, then every other 1-D dataset of that length.
  std::vector<std::string> order;
  for (const auto& c : sweep_summary_columns())
    if (std::find(names.begin(), names.end(), c.name) != names.end()) order.push_back(c.name);
  for (const auto& n : names)
    if (n != "point" && std::find(order.begin(), order.end(), n) == order.end()) order.push_back(n);
  for (const auto& name : order) {
    const auto shape = h.shape(name);
    if (shape.size() != 1) continue;  // a scalar or a matrix is not a column
    if (!sized) {
      t.rows_ = shape[0];
      sized = true;
    }
    if (shape[0] != t.rows_) {
      if (find_summary_column(name))
        throw InputError(path.string() + ": dataset '" + name + "' has " + std::to_string(shape[0]) +
                         " rows, the others " + std::to_string(t.rows_));
      continue;  // a coordinate of another axis
    }
    const SummaryColumn* c = find_summary_column(name);
    try {
      if (c && c->type == SummaryColumn::Type::Text && h.has_attr(name, "codes")) {
        // summaries written before the boundary was text: integer codes, "0:pbc 1:ebc 2:dbc"
        std::map<std::int64_t, std::string> code;
        std::istringstream in(h.attr_string(name, "codes"));
        for (std::string kv; in >> kv;)
          if (const auto colon = kv.find(':'); colon != std::string::npos)
            code[std::stoll(kv.substr(0, colon))] = kv.substr(colon + 1);
        auto& out = t.txt_[name];
        for (auto v : h.integer(name)) out.push_back(code.count(v) ? code[v] : std::to_string(v));
      } else if (c && c->type == SummaryColumn::Type::Text) {
        t.txt_[name] = h.text(name);
      } else {
        auto v = h.real(name);
        t.num_[name] = std::move(v);
      }
    } catch (const InputError&) {
      try {
        t.txt_[name] = h.text(name);  // a text column the registry does not know
      } catch (const InputError&) {
        continue;
      }
    }
    t.order_.push_back(name);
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
