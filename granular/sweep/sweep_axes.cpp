#include "granular/sweep/sweep_axes.hpp"

#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "common/error.hpp"
#include "granular/scene_schema.hpp"

namespace lf::granular::sweep {

namespace {

// The keys a sweep sets itself, and where they are given instead.
constexpr std::pair<const char*, const char*> kOwnKeys[] = {{"drive.omega", "sweep.omega"},
                                                            {"box.x_boundary", "sweep.boundaries"},
                                                            {"run.seed", "sweep.seed and sweep.seeds"},
                                                            {"run.duration", "sweep.duration"}};

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') o += "\\n";
    else if (c == '\t') o += "\\t";
    else o += c;
  }
  return o + "\"";
}

// A directory-safe form: letters, digits, '.', '+' and '-' kept, anything else '_'.
std::string safe(const std::string& s) {
  std::string o;
  for (char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '+' || c == '-';
    o += keep ? c : '_';
  }
  return o;
}

// The one key of a parsed entry ("a.b = [..]" parses as a table a holding b) and its node.
const toml::node* single_leaf(const toml::table& t, std::string& key) {
  if (t.size() != 1) return nullptr;
  for (auto&& [k, node] : t) {  // the one entry (the iterator yields references into t)
    key += (key.empty() ? "" : ".") + std::string(k.str());
    if (const auto* sub = node.as_table()) return single_leaf(*sub, key);
    return &node;
  }
  return nullptr;
}

AxisValue value_of(const KeySpec& spec, const toml::node& n, const std::string& where) {
  AxisValue v;
  v.key = spec.key;
  auto wrong = [&](const char* want) {
    std::ostringstream got;
    n.visit([&](const auto& x) { got << x; });
    return InputError(fmt::format("{}: {} takes {}, and {} is not", where, spec.key, want, got.str()));
  };
  switch (spec.type) {
    case KeyType::Real: {
      if (!n.is_number()) throw wrong("numbers");
      const double x = n.is_integer() ? static_cast<double>(*n.value<std::int64_t>()) : *n.value<double>();
      std::string lit = fmt::format("{:.17g}", x);  // exact to the last bit
      if (lit.find_first_of(".eEn") == std::string::npos) lit += ".0";
      v.literal = lit;
      v.text = fmt::format("{}", x);  // the shortest form that reads back as x
      v.value = x;
      break;
    }
    case KeyType::Integer: {
      if (!n.is_integer()) throw wrong("integers");
      const auto x = *n.value<std::int64_t>();
      v.literal = v.text = fmt::format("{}", x);
      v.value = x;
      break;
    }
    case KeyType::Boolean: {
      if (!n.is_boolean()) throw wrong("true or false");
      const bool x = *n.value<bool>();
      v.literal = v.text = x ? "true" : "false";
      v.value = x;
      break;
    }
    case KeyType::String:
    case KeyType::Choice: {
      if (!n.is_string()) throw wrong("strings");
      const auto x = *n.value<std::string>();
      // the value is a cell of summary.csv, which quotes nothing
      if (x.find_first_of(",\"\n\r") != std::string::npos)
        throw InputError(fmt::format("{}: {} = {}: an axis value may not hold a comma, a quote or a line break "
                                     "(it is a cell of summary.csv)",
                                     where, spec.key, quoted(x)));
      v.literal = quoted(x);
      v.text = safe(x);
      v.value = x;
      break;
    }
    default:
      throw InputError(fmt::format("{}: {} takes a list, and an axis runs over a key of one value", where, spec.key));
  }
  // type and range as the granular schema states them, with its message
  try {
    (void)Scene::defaults(granular_schema(), {v.key + "=" + v.literal});
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
  return v;
}

}  // namespace

std::vector<Axis> parse_axes(const std::vector<std::string>& entries, const std::vector<std::string>& sets,
                             const std::string& origin) {
  std::set<std::string> set_keys;
  for (const auto& s : sets) {
    std::string k = s.substr(0, s.find('='));
    k.erase(0, k.find_first_not_of(" \t"));
    k.erase(k.find_last_not_of(" \t") + 1);
    set_keys.insert(k);
  }
  std::vector<Axis> axes;
  for (const auto& entry : entries) {
    const std::string where = fmt::format("{}: sweep.axes entry '{}'", origin, entry);
    toml::table t;
    try {
      t = toml::parse(entry, origin);
    } catch (const toml::parse_error& e) {
      throw InputError(fmt::format("{}: expected KEY = [VALUE, ...] ({})", where, e.description()));
    }
    std::string key;
    const toml::node* leaf = single_leaf(t, key);
    if (!leaf) throw InputError(fmt::format("{}: expected one KEY = [VALUE, ...]", where));
    const KeySpec* spec = granular_schema().find(key);
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& k : granular_schema().keys()) names.push_back(k.key);
      throw InputError(fmt::format("{}: unknown key '{}' in a granular scene (did you mean '{}'?)", where, key,
                                   nearest_key(key, names)));
    }
    for (const auto& [own, instead] : kOwnKeys)
      if (key == own) throw InputError(fmt::format("{}: {} is the sweep's own axis: give it in {}", where, key, instead));
    if (set_keys.count(key)) throw InputError(fmt::format("{}: {} is also in sweep.set: give it in one place", where, key));
    for (const auto& a : axes)
      if (a.key == key) throw InputError(fmt::format("{}: {} is an axis twice", where, key));
    const auto* list = leaf->as_array();
    if (!list || list->empty()) throw InputError(fmt::format("{}: {} needs a non-empty list of values", where, key));
    Axis axis{key, {}};
    std::set<std::string> texts;
    for (const auto& n : *list) {
      AxisValue v = value_of(*spec, n, where);
      if (!texts.insert(v.text).second)
        throw InputError(fmt::format("{}: {} = {} appears twice (or two of its values would share a point's "
                                     "directory name)",
                                     where, key, v.value.is_string() ? v.literal : v.text));
      axis.values.push_back(std::move(v));
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<std::vector<AxisValue>> axis_combinations(const std::vector<Axis>& axes) {
  std::vector<std::vector<AxisValue>> out{{}};
  for (const auto& axis : axes) {
    std::vector<std::vector<AxisValue>> next;
    next.reserve(out.size() * axis.values.size());
    for (const auto& c : out)
      for (const auto& v : axis.values) {
        next.push_back(c);
        next.back().push_back(v);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace lf::granular::sweep
