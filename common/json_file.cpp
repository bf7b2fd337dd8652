#include "common/json_file.hpp"

#include <fstream>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf {

std::optional<nlohmann::json> try_read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot open '{}'", path.string()));
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(fmt::format("'{}' is not JSON", path.string()));
  return j;
}

}  // namespace lf
