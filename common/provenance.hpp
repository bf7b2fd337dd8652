#pragma once
// Where a result came from: written into every output so it can be re-run from the file
// alone (`--from OUTPUT.h5` reads /scene back).
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace lf {

class H5Writer;
class Scene;

struct Provenance {
  std::string program = "leidenfrost";
  std::string version;
  std::string git_revision;
  std::string command_line;
  std::string start_time;  // ISO 8601, UTC
  std::string host;
  std::uint64_t seed = 0;
  static Provenance now(std::uint64_t seed);  // fills version, revision, time, host, command
};

void set_command_line(int argc, char** argv);  // called once by main()

// Root attributes (program, version, git_revision, command_line, start_time, host, seed)
// and the string dataset /scene holding the fully resolved TOML.
void write_provenance(H5Writer& out, const Provenance& p, const Scene* scene);
// The resolved TOML stored in a file written by write_provenance (for --from).
std::string read_scene_text(const std::string& h5_path);

nlohmann::json to_json(const Provenance& p);

}  // namespace lf
