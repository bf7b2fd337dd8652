#pragma once
// JSON files the program wrote itself (a sweep point's result.json, a pipeline's cost.json),
// read back in one way: a file that is not JSON is named in the error.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

namespace lf {

// Throws InputError naming the file when it cannot be opened or is not JSON.
nlohmann::json read_json_file(const std::filesystem::path& path);
// nullopt when the file is absent, cannot be opened or is not JSON (a point whose
// result.json is missing or torn is simply not finished).
std::optional<nlohmann::json> try_read_json_file(const std::filesystem::path& path);

}  // namespace lf
