#include "common/provenance.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include <fmt/format.h>

#include "common/h5.hpp"
#include "common/scene.hpp"
#include "common/version.hpp"

namespace lf {

namespace {
std::string& command_line_store() {
  static std::string s;
  return s;
}
}  // namespace

void set_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const bool plain = a.find_first_of(" \t\"'\\$") == std::string::npos && !a.empty();
    if (i) s += ' ';
    if (plain) {
      s += a;
    } else {
      s += '\'';
      s += a;
      s += '\'';
    }
  }
  command_line_store() = s;
}

Provenance Provenance::now(std::uint64_t seed) {
  Provenance p;
  p.version = kVersion;
  p.git_revision = kGitRevision;
  p.command_line = command_line_store();
  p.seed = seed;
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  p.start_time = buf;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) p.host = host;
  return p;
}

void write_provenance(H5Writer& out, const Provenance& p, const Scene* scene) {
  out.attr("/", "program", p.program);
  out.attr("/", "version", p.version);
  out.attr("/", "git_revision", p.git_revision);
  out.attr("/", "command_line", p.command_line);
  out.attr("/", "start_time", p.start_time);
  out.attr("/", "host", p.host);
  out.attr("/", "seed", static_cast<std::int64_t>(p.seed));
  if (scene) {
    out.attr("/", "scene_kind", scene->schema().kind());
    out.attr("/", "scene_origin", scene->origin());
    out.string_dataset("scene", scene->to_toml(),
                       "the fully resolved scene (TOML, every default filled); re-run with --from");
  }
}

std::string read_scene_text(const std::string& h5_path) {
  H5Reader r(h5_path);
  return r.string("/scene");
}

nlohmann::json to_json(const Provenance& p) {
  return {{"program", p.program},         {"version", p.version},   {"git_revision", p.git_revision},
          {"command_line", p.command_line}, {"start_time", p.start_time}, {"host", p.host},
          {"seed", p.seed}};
}

}  // namespace lf
