#pragma once
// The program's two kinds of failure, mapped to exit codes by app/main.cpp:
// InputError (bad usage, bad scene file, bad data file) -> exit 2, before any work;
// RunError (something broke while running: blow-up, I/O failure)      -> exit 1.
#include <stdexcept>
#include <string>

namespace lf {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace lf
