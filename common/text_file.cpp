#include "common/text_file.hpp"

#include <fstream>

#include <fmt/format.h>

#include "common/error.hpp"

namespace lf {

void write_text_atomic(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream f(partial, std::ios::binary);
    if (!f) throw InputError(fmt::format("cannot write '{}'", path.string()));
    f << text;
    if (!f) throw RunError(fmt::format("writing '{}' failed", partial.string()));
  }
  std::filesystem::rename(partial, path);
}

}  // namespace lf
