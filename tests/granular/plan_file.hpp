#pragma once
// A sweep file for the tests: [sweep] with the narrow EBC scene as its base, then `body`,
// written as NAME in a directory of `dir_name` under the temporary directory.
#include <filesystem>
#include <fstream>
#include <string>

namespace lf::test {

inline std::filesystem::path write_plan(const std::string& dir_name, const std::string& name, const std::string& body) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / dir_name;
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << "[sweep]\nscene = \"" LF_SOURCE_DIR "/configs/granular/narrow_ebc.toml\"\n" << body;
  return p;
}

}  // namespace lf::test
