#pragma once
// Scene files: TOML, validated against a schema that gives every key a type, a default,
// a range (or a list of choices), a unit and one line of documentation.
//
//   SceneSchema s("granular");
//   s.real("drive.omega", 33.0, 0.0, 1e4, "1/sqrt(d/g)", "angular frequency of the drive");
//   s.choice("box.x_boundary", "ebc", {"pbc", "ebc", "dbc"}, "x boundaries");
//   Scene sc = Scene::load(s, "configs/granular/narrow_ebc.toml", {"drive.omega=35"});
//   double w = sc.real("drive.omega");
//
// Unknown keys, wrong types and values out of range throw InputError naming the file,
// the key, the allowed range, and for unknown keys the nearest valid key. Nothing else
// in the project parses TOML: every module declares its schema and reads a Scene.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace lf {

enum class KeyType { Real, Integer, Boolean, String, Choice, RealList, IntegerList, StringList };

struct KeySpec {
  std::string key;  // dotted: "section.name"
  KeyType type = KeyType::Real;
  double lo = 0, hi = 0;             // closed range for numbers (and list elements)
  std::vector<std::string> choices;  // for Choice and (if non-empty) StringList elements
  std::string unit;
  std::string doc;
  // default, as the resolved value
  std::variant<double, std::int64_t, bool, std::string, std::vector<double>,
               std::vector<std::int64_t>, std::vector<std::string>>
      def;
};

class SceneSchema {
 public:
  explicit SceneSchema(std::string kind) : kind_(std::move(kind)) {}
  SceneSchema& real(const std::string& key, double def, double lo, double hi, std::string unit,
                    std::string doc);
  SceneSchema& integer(const std::string& key, std::int64_t def, std::int64_t lo, std::int64_t hi,
                       std::string doc);
  SceneSchema& boolean(const std::string& key, bool def, std::string doc);
  SceneSchema& string(const std::string& key, std::string def, std::string doc);
  SceneSchema& choice(const std::string& key, std::string def, std::vector<std::string> choices,
                      std::string doc);
  SceneSchema& real_list(const std::string& key, std::vector<double> def, double lo, double hi,
                         std::string unit, std::string doc);
  SceneSchema& integer_list(const std::string& key, std::vector<std::int64_t> def,
                            std::int64_t lo, std::int64_t hi, std::string doc);
  SceneSchema& string_list(const std::string& key, std::vector<std::string> def,
                           std::vector<std::string> allowed, std::string doc);

  const std::string& kind() const { return kind_; }
  const std::vector<KeySpec>& keys() const { return keys_; }
  const KeySpec* find(const std::string& key) const;
  // Markdown table of every key (docs/scenes.md is generated from this).
  std::string markdown() const;

 private:
  SceneSchema& add(KeySpec k);
  std::string kind_;
  std::vector<KeySpec> keys_;
};

class Scene {
 public:
  using Value = decltype(KeySpec::def);

  // Parse `file`, apply `sets` ("section.key=value", TOML literal syntax; a bare word is
  // taken as a string), validate, fill defaults. Throws InputError.
  static Scene load(const SceneSchema& schema, const std::filesystem::path& file,
                    const std::vector<std::string>& sets = {});
  static Scene parse(const SceneSchema& schema, const std::string& toml_text,
                     const std::string& origin, const std::vector<std::string>& sets = {});
  // All defaults (the built-in default scene), with optional overrides.
  static Scene defaults(const SceneSchema& schema, const std::vector<std::string>& sets = {});

  double real(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::string& str(const std::string& key) const;  // String and Choice
  const std::vector<double>& real_list(const std::string& key) const;
  const std::vector<std::int64_t>& integer_list(const std::string& key) const;
  const std::vector<std::string>& string_list(const std::string& key) const;

  // Was the key written in the file or by --set (rather than defaulted)?
  bool given(const std::string& key) const;
  // Change one value after loading (validated like --set), e.g. a sweep point's omega.
  void set(const std::string& assignment);

  // The fully resolved scene as TOML (every key, defaults filled), re-loadable by parse().
  std::string to_toml() const;
  const std::string& origin() const { return origin_; }
  const SceneSchema& schema() const { return *schema_; }

 private:
  const Value& get(const std::string& key, KeyType t) const;
  const SceneSchema* schema_ = nullptr;
  std::string origin_;
  std::map<std::string, Value> values_;
  std::map<std::string, bool> given_;
};

// A TOML float literal (33 -> "33.0"), exact to the last bit: for building --set overrides.
std::string toml_real(double x);
// A TOML basic string literal (quoted, escaped): for building --set overrides.
std::string toml_string(const std::string& s);

// Nearest key by edit distance, for "did you mean" messages.
std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace lf
