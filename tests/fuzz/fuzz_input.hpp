#pragma once
// Shared by the fuzz targets: what counts as a correct answer to a bad input (an
// InputError, exit 2), and a per-process scratch file for readers that take a path.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"

namespace lf::fuzz {

// Runs `f`; an InputError (the program's "bad input, exit 2") is the right answer to a
// bad input. Anything else escaping (std::logic_error, bad_alloc, RunError from a reader)
// propagates and libFuzzer reports it as a crash.
template <class F>
void refused_or_read(F&& f) {
  try {
    f();
  } catch (const lf::InputError&) {
  }
}

// The input bytes as a file (readers that take a path: HDF5, CSV, sweep plans).
inline std::filesystem::path scratch_file(const std::uint8_t* data, std::size_t size, const char* ext) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("lf_fuzz_" + std::to_string(::getpid()) + ext);
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                             static_cast<std::streamsize>(size));
  return p;
}

// Splits the input at the first NUL byte: the document, then its --set lines.
inline std::pair<std::string, std::vector<std::string>> document_and_sets(const std::uint8_t* data,
                                                                           std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const auto nul = all.find('\0');
  std::pair<std::string, std::vector<std::string>> out{all.substr(0, nul), {}};
  if (nul == std::string::npos) return out;
  std::size_t pos = nul + 1;
  while (pos < all.size()) {
    const auto e = all.find('\n', pos);
    out.second.push_back(all.substr(pos, e == std::string::npos ? std::string::npos : e - pos));
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  return out;
}

}  // namespace lf::fuzz
