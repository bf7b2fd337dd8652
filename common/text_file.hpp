#pragma once
// Text files written whole or not at all: into PATH.partial, then renamed over PATH, so an
// interrupted write never leaves a truncated file where a reader looks.
#include <filesystem>
#include <string_view>

namespace lf {

// Throws InputError when PATH.partial cannot be opened (a bad output path is the user's),
// RunError when the write fails.
void write_text_atomic(const std::filesystem::path& path, std::string_view text);

}  // namespace lf
