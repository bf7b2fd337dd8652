#include "common/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "common/error.hpp"

namespace lf {

namespace {

const char* type_name(KeyType t) {
  switch (t) {
    case KeyType::Real: return "a number";
    case KeyType::Integer: return "an integer";
    case KeyType::Boolean: return "true or false";
    case KeyType::String: return "a string";
    case KeyType::Choice: return "a string";
    case KeyType::RealList: return "a list of numbers";
    case KeyType::IntegerList: return "a list of integers";
    case KeyType::StringList: return "a list of strings";
  }
  return "?";
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string fmt_real(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (std::isnan(x)) return "nan";
  std::string s = fmt::format("{}", x);  // shortest round-trip form
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default: o += c;
    }
  }
  return o + "\"";
}

std::string range_text(const KeySpec& k) {
  switch (k.type) {
    case KeyType::Real:
    case KeyType::RealList: return fmt::format("[{}, {}]", fmt_real(k.lo), fmt_real(k.hi));
    case KeyType::Integer:
    case KeyType::IntegerList: {
      // Bounds are held as doubles: beyond 2^63 they would not convert back, so say so in words.
      auto bound = [](double b) -> std::string {
        if (b >= 9.2e18) return "max";
        if (b <= -9.2e18) return "min";
        return std::to_string(static_cast<std::int64_t>(b));
      };
      return fmt::format("[{}, {}]", bound(k.lo), bound(k.hi));
    }
    case KeyType::Choice: return "one of {" + join(k.choices) + "}";
    case KeyType::StringList:
      return k.choices.empty() ? "strings" : "each one of {" + join(k.choices) + "}";
    default: return type_name(k.type);
  }
}

std::string value_text(const Scene::Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) return fmt_real(x);
        else if constexpr (std::is_same_v<T, std::int64_t>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) return quote(x);
        else {
          std::string s = "[";
          for (std::size_t i = 0; i < x.size(); ++i) {
            if (i) s += ", ";
            if constexpr (std::is_same_v<T, std::vector<double>>) s += fmt_real(x[i]);
            else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) s += std::to_string(x[i]);
            else s += quote(x[i]);
          }
          return s + "]";
        }
      },
      v);
}

// Convert one TOML node to the key's type, checking type and range.
Scene::Value convert(const KeySpec& k, const toml::node& n, const std::string& where) {
  auto bad_type = [&](const std::string& got) {
    return InputError(fmt::format("{}: key '{}' must be {} (got {}); allowed: {}", where, k.key,
                                  type_name(k.type), got, range_text(k)));
  };
  auto got_text = [&](const toml::node& x) {
    std::ostringstream os;
    x.visit([&](const auto& v) { os << v; });
    return os.str();
  };
  auto check_real = [&](double x) {
    if (!(x >= k.lo && x <= k.hi))
      throw InputError(fmt::format("{}: {} = {} is out of range {} ({}{})", where, k.key,
                                   fmt_real(x), range_text(k), k.doc,
                                   k.unit.empty() ? "" : ", in " + k.unit));
    return x;
  };
  auto check_int = [&](std::int64_t x) {
    if (!(static_cast<double>(x) >= k.lo && static_cast<double>(x) <= k.hi))
      throw InputError(fmt::format("{}: {} = {} is out of range {} ({})", where, k.key, x,
                                   range_text(k), k.doc));
    return x;
  };
  auto as_real = [&](const toml::node& x) -> double {
    if (auto f = x.as_floating_point()) return check_real(f->get());
    if (auto i = x.as_integer()) return check_real(static_cast<double>(i->get()));
    throw bad_type(got_text(x));
  };
  auto as_int = [&](const toml::node& x) -> std::int64_t {
    if (auto i = x.as_integer()) return check_int(i->get());
    throw bad_type(got_text(x));
  };
  auto as_choice = [&](const toml::node& x) -> std::string {
    auto s = x.as_string();
    if (!s) throw bad_type(got_text(x));
    const std::string v = s->get();
    if (!k.choices.empty() &&
        std::find(k.choices.begin(), k.choices.end(), v) == k.choices.end()) {
      throw InputError(fmt::format("{}: {} = \"{}\" is not allowed; allowed: {}{}", where, k.key, v,
                                   range_text(k),
                                   fmt::format(" (did you mean \"{}\"?)", nearest_key(v, k.choices))));
    }
    return v;
  };
  switch (k.type) {
    case KeyType::Real: return as_real(n);
    case KeyType::Integer: return as_int(n);
    case KeyType::Boolean:
      if (auto b = n.as_boolean()) return b->get();
      throw bad_type(got_text(n));
    case KeyType::String:
      if (auto s = n.as_string()) return std::string(s->get());
      throw bad_type(got_text(n));
    case KeyType::Choice: return as_choice(n);
    case KeyType::RealList:
    case KeyType::IntegerList:
    case KeyType::StringList: {
      auto a = n.as_array();
      if (!a) throw bad_type(got_text(n));
      if (k.type == KeyType::RealList) {
        std::vector<double> v;
        for (auto& e : *a) v.push_back(as_real(e));
        return v;
      }
      if (k.type == KeyType::IntegerList) {
        std::vector<std::int64_t> v;
        for (auto& e : *a) v.push_back(as_int(e));
        return v;
      }
      std::vector<std::string> v;
      for (auto& e : *a) v.push_back(as_choice(e));
      return v;
    }
  }
  throw bad_type(got_text(n));
}

// Flatten tables into dotted keys.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [key, node] : t) {
    const std::string full = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (auto sub = node.as_table()) flatten(*sub, full, out);
    else out.emplace_back(full, &node);
  }
}

std::vector<std::string> all_keys(const SceneSchema& s) {
  std::vector<std::string> v;
  for (auto& k : s.keys()) v.push_back(k.key);
  return v;
}

}  // namespace

std::string toml_real(double x) {
  std::string s = fmt::format("{:.17g}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  std::size_t bd = ~std::size_t{0};
  for (auto& c : candidates) {
    // Matching the last component exactly (right name, wrong section) counts as close.
    std::size_t d = distance(key, c);
    auto tail = [](const std::string& s) { return s.substr(s.rfind('.') + 1); };
    if (tail(key) == tail(c)) d = std::min<std::size_t>(d, 1);
    if (d < bd) bd = d, best = c;
  }
  return best;
}

// ---------------- SceneSchema ----------------

SceneSchema& SceneSchema::add(KeySpec k) {
  if (find(k.key)) throw std::logic_error("scene schema " + kind_ + ": key declared twice: " + k.key);
  keys_.push_back(std::move(k));
  return *this;
}

SceneSchema& SceneSchema::real(const std::string& key, double def, double lo, double hi,
                               std::string unit, std::string doc) {
  return add({key, KeyType::Real, lo, hi, {}, std::move(unit), std::move(doc), def});
}
SceneSchema& SceneSchema::integer(const std::string& key, std::int64_t def, std::int64_t lo,
                                  std::int64_t hi, std::string doc) {
  return add({key, KeyType::Integer, double(lo), double(hi), {}, "", std::move(doc), def});
}
SceneSchema& SceneSchema::boolean(const std::string& key, bool def, std::string doc) {
  return add({key, KeyType::Boolean, 0, 0, {}, "", std::move(doc), def});
}
SceneSchema& SceneSchema::string(const std::string& key, std::string def, std::string doc) {
  return add({key, KeyType::String, 0, 0, {}, "", std::move(doc), std::move(def)});
}
SceneSchema& SceneSchema::choice(const std::string& key, std::string def,
                                 std::vector<std::string> choices, std::string doc) {
  return add({key, KeyType::Choice, 0, 0, std::move(choices), "", std::move(doc), std::move(def)});
}
SceneSchema& SceneSchema::real_list(const std::string& key, std::vector<double> def, double lo,
                                    double hi, std::string unit, std::string doc) {
  return add({key, KeyType::RealList, lo, hi, {}, std::move(unit), std::move(doc), std::move(def)});
}
SceneSchema& SceneSchema::integer_list(const std::string& key, std::vector<std::int64_t> def,
                                       std::int64_t lo, std::int64_t hi, std::string doc) {
  return add({key, KeyType::IntegerList, double(lo), double(hi), {}, "", std::move(doc), std::move(def)});
}
SceneSchema& SceneSchema::string_list(const std::string& key, std::vector<std::string> def,
                                      std::vector<std::string> allowed, std::string doc) {
  return add({key, KeyType::StringList, 0, 0, std::move(allowed), "", std::move(doc), std::move(def)});
}

const KeySpec* SceneSchema::find(const std::string& key) const {
  for (auto& k : keys_)
    if (k.key == key) return &k;
  return nullptr;
}

std::string SceneSchema::markdown() const {
  std::string s = "| key | default | allowed | unit | meaning |\n|---|---|---|---|---|\n";
  for (auto& k : keys_) {
    std::string allowed = range_text(k);
    for (auto& c : allowed)
      if (c == '|') c = '/';
    s += fmt::format("| `{}` | `{}` | {} | {} | {} |\n", k.key, value_text(k.def), allowed, k.unit, k.doc);
  }
  return s;
}

// ---------------- Scene ----------------

Scene Scene::defaults(const SceneSchema& schema, const std::vector<std::string>& sets) {
  Scene sc;
  sc.schema_ = &schema;
  sc.origin_ = "built-in default " + schema.kind() + " scene";
  for (auto& k : schema.keys()) {
    sc.values_[k.key] = k.def;
    sc.given_[k.key] = false;
  }
  for (auto& s : sets) sc.set(s);
  return sc;
}

Scene Scene::parse(const SceneSchema& schema, const std::string& text, const std::string& origin,
                   const std::vector<std::string>& sets) {
  Scene sc = defaults(schema);
  sc.origin_ = origin;
  toml::table tbl;
  try {
    tbl = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(fmt::format("{}:{}:{}: TOML syntax error: {}", origin, b.line, b.column,
                                 e.description()));
  }
  std::vector<std::pair<std::string, const toml::node*>> flat;
  flatten(tbl, "", flat);
  const auto names = all_keys(schema);
  for (auto& [key, node] : flat) {
    const KeySpec* k = schema.find(key);
    if (!k) {
      throw InputError(fmt::format("{}: unknown key '{}' in a {} scene (did you mean '{}'?)", origin,
                                   key, schema.kind(), nearest_key(key, names)));
    }
    sc.values_[key] = convert(*k, *node, origin);
    sc.given_[key] = true;
  }
  for (auto& s : sets) sc.set(s);
  return sc;
}

Scene Scene::load(const SceneSchema& schema, const std::filesystem::path& file,
                  const std::vector<std::string>& sets) {
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("cannot read scene file '{}'", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(schema, ss.str(), file.string(), sets);
}

void Scene::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected section.key=value", assignment));
  std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto trim = [](std::string& s) {
    s.erase(0, s.find_first_not_of(" \t"));
    s.erase(s.find_last_not_of(" \t") + 1);
  };
  trim(key);
  trim(value);
  const KeySpec* k = schema_->find(key);
  if (!k)
    throw InputError(fmt::format("--set: unknown key '{}' in a {} scene (did you mean '{}'?)", key,
                                 schema_->kind(), nearest_key(key, all_keys(*schema_))));
  toml::table t;
  try {
    t = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    t = toml::table{{"v", value}};  // a bare word is a string
  }
  if ((k->type == KeyType::String || k->type == KeyType::Choice) && !t["v"].is_string())
    t = toml::table{{"v", value}};
  values_[key] = convert(*k, *t.get("v"), "--set " + key);
  given_[key] = true;
}

const Scene::Value& Scene::get(const std::string& key, KeyType t) const {
  const KeySpec* k = schema_ ? schema_->find(key) : nullptr;
  if (!k) throw std::logic_error("scene key not in the " + (schema_ ? schema_->kind() : std::string("?")) +
                                 " schema: " + key);
  const bool ok = k->type == t || (t == KeyType::String && k->type == KeyType::Choice);
  if (!ok) throw std::logic_error("scene key read with the wrong type: " + key);
  return values_.at(key);
}

double Scene::real(const std::string& key) const { return std::get<double>(get(key, KeyType::Real)); }
std::int64_t Scene::integer(const std::string& key) const {
  return std::get<std::int64_t>(get(key, KeyType::Integer));
}
bool Scene::boolean(const std::string& key) const { return std::get<bool>(get(key, KeyType::Boolean)); }
const std::string& Scene::str(const std::string& key) const {
  return std::get<std::string>(get(key, KeyType::String));
}
const std::vector<double>& Scene::real_list(const std::string& key) const {
  return std::get<std::vector<double>>(get(key, KeyType::RealList));
}
const std::vector<std::int64_t>& Scene::integer_list(const std::string& key) const {
  return std::get<std::vector<std::int64_t>>(get(key, KeyType::IntegerList));
}
const std::vector<std::string>& Scene::string_list(const std::string& key) const {
  return std::get<std::vector<std::string>>(get(key, KeyType::StringList));
}
bool Scene::given(const std::string& key) const {
  auto it = given_.find(key);
  return it != given_.end() && it->second;
}

std::string Scene::to_toml() const {
  std::string out = fmt::format("# resolved {} scene (every key, defaults filled) from {}\n",
                                schema_->kind(), origin_);
  // Top-level keys first, then each section once, in the order the schema declares them.
  std::vector<std::string> sections;
  for (auto& k : schema_->keys()) {
    const auto dot = k.key.rfind('.');
    const std::string sec = dot == std::string::npos ? "" : k.key.substr(0, dot);
    if (std::find(sections.begin(), sections.end(), sec) == sections.end()) sections.push_back(sec);
  }
  std::stable_partition(sections.begin(), sections.end(), [](auto& s) { return s.empty(); });
  for (auto& sec : sections) {
    if (!sec.empty()) out += "\n[" + sec + "]\n";
    for (auto& k : schema_->keys()) {
      const auto dot = k.key.rfind('.');
      if ((dot == std::string::npos ? "" : k.key.substr(0, dot)) != sec) continue;
      const std::string name = dot == std::string::npos ? k.key : k.key.substr(dot + 1);
      out += fmt::format("{} = {}\n", name, value_text(values_.at(k.key)));
    }
  }
  return out;
}

}  // namespace lf
