// A driver for the fuzz targets without libFuzzer (the GCC build): every input file
// (or every file of an input directory) is run once, so the crash inputs under
// tests/fuzz/regressions/ are regression tests. With --seconds S and/or --runs N it then
// mutates the inputs (bit flips, byte edits, insertions, deletions, splices) until either
// ends, a smoke run of the target; --seed K (default 1) picks the mutations. A crash aborts
// the process; ctest reports it. With --keep FILE each mutated input is written to FILE
// before it runs, so a crash leaves it there (the makings of a regression input). With
// --crashes DIR each mutated input runs in a child process, and one that crashes is written
// to DIR (crash-K, K its number in the sequence) while the run goes on, for triage: a target
// that meets a known crash in a library can still be searched for crashes in the project.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <sys/wait.h>
#include <unistd.h>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::uint8_t> slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void mutate(std::vector<std::uint8_t>& v, const std::vector<std::vector<std::uint8_t>>& all, std::mt19937_64& g) {
  const int edits = 1 + static_cast<int>(g() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = v.empty() ? 0 : g() % v.size();
    switch (g() % 6) {
      case 0: if (!v.empty()) v[at] ^= static_cast<std::uint8_t>(1u << (g() % 8)); break;
      case 1: if (!v.empty()) v[at] = static_cast<std::uint8_t>(g()); break;
      case 2: v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(g())); break;
      case 3: if (!v.empty()) v.erase(v.begin() + static_cast<std::ptrdiff_t>(at)); break;
      case 4: {  // a digit or punctuation, the text readers' interesting bytes
        static const char pool[] = "0123456789-+.eE=[]\"'#,:\n\0 infa";
        if (!v.empty()) v[at] = static_cast<std::uint8_t>(pool[g() % (sizeof(pool) - 1)]);
        break;
      }
      default: {  // splice a piece of another input
        const auto& o = all[g() % all.size()];
        if (o.empty()) break;
        const std::size_t from = g() % o.size(), len = 1 + g() % std::min<std::size_t>(64, o.size() - from);
        v.insert(v.begin() + static_cast<std::ptrdiff_t>(at), o.begin() + static_cast<std::ptrdiff_t>(from),
                 o.begin() + static_cast<std::ptrdiff_t>(from + len));
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 0;
  std::size_t max_runs = 0;  // 0: until --seconds ends
  std::uint64_t seed = 1;
  std::string keep, crashes;
  std::vector<std::vector<std::uint8_t>> inputs;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--seconds" && a + 1 < argc) {
      seconds = std::stod(argv[++a]);
      continue;
    }
    if (arg == "--runs" && a + 1 < argc) {
      max_runs = std::stoull(argv[++a]);
      continue;
    }
    if (arg == "--seed" && a + 1 < argc) {
      seed = std::stoull(argv[++a]);
      continue;
    }
    if (arg == "--crashes" && a + 1 < argc) {
      crashes = argv[++a];
      std::filesystem::create_directories(crashes);
      continue;
    }
    if (arg == "--keep" && a + 1 < argc) {
      keep = argv[++a];
      continue;
    }
    const std::filesystem::path p(arg);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;  // sorted: the same mutations on every machine
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) inputs.push_back(slurp(f));
    } else if (std::filesystem::is_regular_file(p)) {
      inputs.push_back(slurp(p));
    }
  }
  for (const auto& v : inputs) LLVMFuzzerTestOneInput(v.data(), v.size());
  std::printf("replayed %zu inputs\n", inputs.size());
  if ((seconds <= 0 && max_runs == 0) || inputs.empty()) return 0;
  std::mt19937_64 g(seed);
  std::size_t runs = 0, crashed = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto end = start + std::chrono::duration<double>(seconds > 0 ? seconds : 1e12);
  while (std::chrono::steady_clock::now() < end && (max_runs == 0 || runs < max_runs)) {
    auto v = inputs[g() % inputs.size()];
    mutate(v, inputs, g);
    if (!keep.empty()) {
      std::ofstream k(keep, std::ios::binary | std::ios::trunc);
      k.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
    }
    ++runs;
    if (crashes.empty()) {
      LLVMFuzzerTestOneInput(v.data(), v.size());
      continue;
    }
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child == 0) {
      LLVMFuzzerTestOneInput(v.data(), v.size());
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    for (const char* ext : {".h5", ".csv", ".toml"}) {  // the child's scratch file (fuzz_input.hpp)
      std::error_code ec;
      std::filesystem::remove(std::filesystem::temp_directory_path() / ("lf_fuzz_" + std::to_string(child) + ext), ec);
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) continue;
    ++crashed;
    const auto f = std::filesystem::path(crashes) / ("crash-" + std::to_string(runs));
    std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size()));
    std::printf("input %zu crashed (%s %d): %s\n", runs, WIFSIGNALED(status) ? "signal" : "exit",
                WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status), f.c_str());
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (crashed == 0)
    std::printf("%zu mutated inputs in %.0f s (seed %llu): no crash\n", runs, took, static_cast<unsigned long long>(seed));
  else
    std::printf("%zu mutated inputs in %.0f s (seed %llu): %zu crashed, kept in %s\n", runs, took,
                static_cast<unsigned long long>(seed), crashed, crashes.c_str());
  return crashed == 0 ? 0 : 1;
}
