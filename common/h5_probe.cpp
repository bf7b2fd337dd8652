// libhdf5 reads a file's metadata in a child process first (h5_probe.hpp).
#include "common/h5_probe.hpp"

#include <hdf5.h>

#include <dirent.h>
#include <fcntl.h>
#include <spawn.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <cstring>
#include <mutex>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5_heap_check.hpp"
#include "common/h5_stored_size.hpp"

extern char** environ;
// present only in a sanitizer's runtime (a weak reference is null otherwise)
extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

namespace lf {
namespace {

// The child's walk. Nothing it reads is kept; it exists to meet libhdf5's crashes here.
struct Walk {
  hid_t file = -1;
  std::filesystem::path path;
  bool heaps_checked = false, heaps_bad = false;
  std::map<std::string, std::string>* refused = nullptr;  // dataset -> check_checksummed_chunks' message

  // This program's own checks refuse what they know before libhdf5 reads it; here a refusal
  // only means "not read in the child", and the parent's reader meets the same check.
  bool heaps(const std::string& what) {
    if (!heaps_checked) {
      heaps_checked = true;
      try {
        check_all_heaps(file, path, what);
      } catch (const InputError&) {
        heaps_bad = true;
      }
    }
    return !heaps_bad;
  }

  // Whether the variable-length strings of an attribute or dataset may be read: their
  // references checked (check_vlen_references), or else every heap of the file.
  bool references(hid_t object, const std::string& what) {
    try {
      return check_vlen_references(file, object, path, what) || heaps(what);
    } catch (const InputError&) {
      return false;
    }
  }

  // Reads n values of type t (from an attribute or a dataset) the way H5Reader would.
  template <class Read>
  void values(hid_t object, hid_t t, hssize_t n, const std::string& what, Read read) {
    if (n <= 0) return;
    const H5T_class_t c = H5Tget_class(t);
    const std::size_t size = H5Tget_size(t);
    const auto count = static_cast<std::size_t>(n);
    if (c == H5T_INTEGER || c == H5T_FLOAT) {
      if (size == 0 || size > 8 || count * 8 > kProbeReadBytes) return;
      std::vector<double> v(count);
      (void)read(H5T_NATIVE_DOUBLE, v.data());
    } else if (c == H5T_STRING && H5Tis_variable_str(t) > 0) {
      if (count * sizeof(char*) > kProbeReadBytes || !references(object, what)) return;
      const hid_t m = H5Tcopy(H5T_C_S1);
      H5Tset_size(m, H5T_VARIABLE);
      H5Tset_cset(m, H5T_CSET_UTF8);
      std::vector<char*> v(count, nullptr);
      if (read(m, v.data()) >= 0) {
        const hsize_t dims = count;
        const hid_t sp = H5Screate_simple(1, &dims, nullptr);
        H5Dvlen_reclaim(m, sp, H5P_DEFAULT, v.data());
        H5Sclose(sp);
      }
      H5Tclose(m);
    } else if (c == H5T_STRING) {
      if (size == 0 || count * size > kProbeReadBytes) return;
      std::vector<char> v(count * size);
      const hid_t m = H5Tcopy(t);
      (void)read(m, v.data());
      H5Tclose(m);
    }
    // other classes (references, compounds of dimension scales) this program never reads
  }

  void attributes(hid_t object, const std::string& where) {
    hsize_t idx = 0;
    struct Ctx {
      Walk* w;
      const std::string* where;
    } ctx{this, &where};
    H5Aiterate2(
        object, H5_INDEX_NAME, H5_ITER_NATIVE, &idx,
        [](hid_t loc, const char* name, const H5A_info_t*, void* data) -> herr_t {
          auto* c = static_cast<Ctx*>(data);
          const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
          if (a < 0) return 0;
          const hid_t t = H5Aget_type(a), sp = H5Aget_space(a);
          if (t >= 0 && sp >= 0)
            c->w->values(a, t, H5Sget_simple_extent_npoints(sp),
                         fmt::format("attribute '{}' of '{}'", name, *c->where),
                         [&](hid_t m, void* buf) { return H5Aread(a, m, buf); });
          if (sp >= 0) H5Sclose(sp);
          if (t >= 0) H5Tclose(t);
          H5Aclose(a);
          return 0;
        },
        &ctx);
  }

  void dataset(hid_t d, const std::string& name) {
    const hid_t t = H5Dget_type(d), sp = H5Dget_space(d);
    if (t >= 0 && sp >= 0) {
      const H5T_class_t c = H5Tget_class(t);
      const bool vlen = c == H5T_STRING && H5Tis_variable_str(t) > 0;
      bool checked = true;
      try {
        if (vlen) {
          // its references are checked where it is read (values)
        } else if (refused->count(name)) {
          checked = false;
        } else {
          check_stored_size(d, path, name);
          // only the datasets read here: a run file's 40 000 chunk lookups take a second or more
          // (h5_stored_size.hpp), and the reader looks up those of each dataset it reads
          const double bytes = static_cast<double>(std::max<hssize_t>(H5Sget_simple_extent_npoints(sp), 0)) *
                               static_cast<double>(std::max<std::size_t>(H5Tget_size(t), 1));
          if (bytes <= static_cast<double>(kProbeReadBytes)) {
            try {
              check_checksummed_chunks(d, path, name);
            } catch (const InputError& e) {
              (*refused)[name] = e.what();
              throw;
            }
          }
        }
      } catch (const InputError&) {
        checked = false;
      }
      if (checked)
        values(d, t, H5Sget_simple_extent_npoints(sp), "dataset '" + name + "'",
               [&](hid_t m, void* buf) { return H5Dread(d, m, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); });
    }
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
  }

  // The links of group `g` (named `where`), each object once (by its address), to a depth of
  // kMaxDepth and at most kMaxLinks links per group (a damaged count is not a reason to spin).
  static constexpr int kMaxDepth = 64;
  static constexpr hsize_t kMaxLinks = hsize_t{1} << 20;
  std::vector<haddr_t> seen;
  std::vector<std::string>* names = nullptr;  // for tests: the objects whose links it follows, in order

  void group(hid_t g, const std::string& where, int depth) {
    H5G_info_t info;
    if (depth > kMaxDepth || H5Gget_info(g, &info) < 0) return;
    const hsize_t n = std::min(info.nlinks, kMaxLinks);
    for (hsize_t i = 0; i < n; ++i) {
      const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_NATIVE, i, nullptr, 0, H5P_DEFAULT);
      if (len <= 0 || len > 65535) continue;
      std::string name(static_cast<std::size_t>(len) + 1, '\0');
      if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_NATIVE, i, name.data(), name.size(), H5P_DEFAULT) < 0)
        continue;
      name.resize(static_cast<std::size_t>(len));
      H5L_info_t link;
      if (H5Lget_info(g, name.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_HARD) continue;
      if (std::find(seen.begin(), seen.end(), link.u.address) != seen.end()) continue;
      seen.push_back(link.u.address);
      const std::string full = where + "/" + name;
      if (names) names->push_back(full);
      const hid_t o = H5Oopen(g, name.c_str(), H5P_DEFAULT);
      if (o < 0) continue;
      H5O_info_t oi;
      if (H5Oget_info2(o, &oi, H5O_INFO_BASIC) >= 0) {
        attributes(o, full);
        if (oi.type == H5O_TYPE_DATASET) dataset(o, full);
        if (oi.type == H5O_TYPE_GROUP) group(o, full, depth + 1);
      }
      H5Oclose(o);
    }
  }

  void all() {
    file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) return;  // not HDF5: the caller's own open says so
    const hid_t root = H5Oopen(file, "/", H5P_DEFAULT);
    if (root >= 0) attributes(root, "/");
    // Every group by the index of its links, one link at a time, not by H5Ovisit: H5Ovisit
    // stops at the first object it cannot decode, and the objects after it were left to the
    // parent, which reaches them by name (the fuzzer's 1 TiB object header: the visit of
    // that file fails after 127 objects, "message not aligned", before /fields, where the
    // parent's H5Dopen2 of /fields/window_samples asked malloc for 2^40 bytes). A link that
    // fails is passed over, and the walk goes on with the next.
    if (root >= 0) group(root, "", 0);
    if (root >= 0) H5Oclose(root);
    H5Fclose(file);
    file = -1;
  }
};

}  // namespace

std::vector<std::string> probe_walk_names(const std::filesystem::path& path) {
  std::map<std::string, std::string> refused;
  std::vector<std::string> names;
  Walk w;
  w.path = path;
  w.refused = &refused;
  w.names = &names;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  w.all();
  return names;
}

namespace {

// A damaged size in the file can make libhdf5 allocate and fill gigabytes before it fails
// or finishes: a variable-length string attribute whose stored base type claims ~2^27 bytes
// per character made H5T__conv_vlen size its buffer at 6.8 GB for a 51-byte string, and the
// child spent 20-30 s and 6.7 GB on it (tests/fuzz/regressions/h5/h5-vlen-base-size-6gb.h5).
// The child reads at most kProbeReadBytes of values at a time, so it runs under an address
// space of what it inherited plus kChildHeadroom: such an allocation fails at once and libhdf5
// returns an error, as it does when malloc fails. Not under a sanitizer, whose shadow memory
// reserves terabytes of address space (there the sanitizer's own allocator limits apply).
constexpr std::uint64_t kChildHeadroom = std::uint64_t{1} << 30;
void limit_address_space() {
  if (__sanitizer_set_death_callback) return;  // a sanitizer's runtime is linked in
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  if (!(statm >> pages)) return;
  const long page = sysconf(_SC_PAGESIZE);
  if (page <= 0) return;
  const rlim_t limit = static_cast<rlim_t>(pages * static_cast<std::uint64_t>(page) + kChildHeadroom);
  struct rlimit r;
  if (getrlimit(RLIMIT_AS, &r) == 0 && (r.rlim_cur == RLIM_INFINITY || r.rlim_cur > limit)) {
    r.rlim_cur = limit;
    (void)setrlimit(RLIMIT_AS, &r);
  }
}

// The child's report, one line per refused dataset: its name, a tab, the message.
[[noreturn]] void child(const std::filesystem::path& path, int out) {
  // The parent's handlers are not the child's: a checkpoint on SIGINT, and a sanitizer's or
  // libFuzzer's report of a crash (libFuzzer's would write the parent's input out as a crash
  // of its own). A crash in libhdf5 here is the expected way out: it must kill the child.
  for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGTRAP, SIGALRM, SIGXCPU}) signal(sig, SIG_DFL);
  // Ctrl-C reaches the whole process group: the parent stops (with its checkpoint), and the
  // child, which ends within its time anyway, must not die of it and call the file damaged
  signal(SIGINT, SIG_IGN);
  signal(SIGTERM, SIG_IGN);
  sigset_t all;
  sigemptyset(&all);
  sigprocmask(SIG_SETMASK, &all, nullptr);
  // Under a sanitizer, an error it reports here (libhdf5 reading outside its buffers through
  // an intercepted memcpy) would also run libFuzzer's death callback, which writes the parent's
  // input out as a crash: the child's death is the answer, not a finding.
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
  limit_address_space();
  int status = 0;
  std::map<std::string, std::string> refused;
  try {
    Walk w;
    w.path = path;
    w.refused = &refused;
    w.all();
  } catch (...) {
    status = 3;  // none is expected: every check's refusal is caught where it is made
  }
  std::string report;
  for (const auto& [name, message] : refused) report += name + '\t' + message + '\n';
  for (std::size_t at = 0; at < report.size();) {
    const ssize_t k = ::write(out, report.data() + at, report.size() - at);
    if (k <= 0) break;
    at += static_cast<std::size_t>(k);
  }
  _exit(status);  // no atexit handlers, no flush of the parent's buffers
}

// A file's version: its identity and times, and a hash of its first and last 64 KiB (the
// superblock and, in this program's files, the newest metadata), since a file rewritten within
// the file system's clock tick keeps its times.
using Version = std::tuple<dev_t, ino_t, off_t, long, long, long, long, std::size_t>;

std::size_t ends_hash(const std::filesystem::path& path, off_t size) {
  constexpr off_t kEnd = 1 << 16;
  std::string bytes(static_cast<std::size_t>(std::min(size, 2 * kEnd)), '\0');
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const off_t head = std::min(size, kEnd), tail = static_cast<off_t>(bytes.size()) - head;
  ssize_t got = ::pread(fd, bytes.data(), static_cast<std::size_t>(head), 0);
  if (tail > 0 && got == head) got += ::pread(fd, bytes.data() + head, static_cast<std::size_t>(tail), size - tail);
  ::close(fd);
  return got == static_cast<ssize_t>(bytes.size()) ? std::hash<std::string>{}(bytes) : 0;
}
std::mutex probed_mutex;
std::map<Version, ProbeResult> probed;

// Whether this process runs one thread (/proc/self/task has one entry). Then a plain fork is
// safe: no other thread can hold libhdf5's global lock (it is built thread-safe) or open a file
// while the child holds copies of the descriptors.
bool single_threaded() {
  DIR* d = ::opendir("/proc/self/task");
  if (!d) return false;
  int n = 0;
  while (const dirent* e = ::readdir(d))
    if (e->d_name[0] != '.') ++n;
  ::closedir(d);
  return n == 1;
}

constexpr const char* kChildFile = "LF_H5_PROBE_FILE";
constexpr const char* kChildSeconds = "LF_H5_PROBE_SECONDS";

// The other way in: this program started again by probe_in_child (posix_spawn of
// /proc/self/exe with kChildFile set, its report on standard output). It runs before main, so
// it works for every program linked with this library (leidenfrost, the tests, the fuzz
// targets) and touches nothing of theirs.
__attribute__((constructor)) void child_entry() {
  const char* file = std::getenv(kChildFile);
  if (!file) return;
  const char* seconds = std::getenv(kChildSeconds);
  alarm(seconds ? static_cast<unsigned>(std::strtoul(seconds, nullptr, 10)) : 60u);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  child(file, 1);
}

// Starts the child: forked when this process has one thread, else a fresh copy of this program
// (a fork of a threaded process could inherit libhdf5's lock held by another thread, and hang).
pid_t fork_child(const std::filesystem::path& path, unsigned seconds, int out, int in) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(in);
    alarm(seconds);
    child(path, out);
  }
  return pid;
}

pid_t start_child(const std::filesystem::path& path, unsigned seconds, int out, int in) {
  if (single_threaded()) return fork_child(path, seconds, out, in);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out, 1);
  // the parent's other descriptors (other threads' HDF5 files, with their locks) stay here
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "LF_H5_PROBE_", 12) != 0) env.emplace_back(*e);
  env.push_back(std::string(kChildFile) + "=" + path.string());
  env.push_back(std::string(kChildSeconds) + "=" + std::to_string(seconds));
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  char name[] = "leidenfrost-h5-probe";
  char* argv[] = {name, nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&actions);
  // no /proc (a chroot, a container without it): a fork, with its small risk, rather than
  // no reading at all
  if (rc != 0) return fork_child(path, seconds, out, in);
  return pid;
}

}  // namespace

ProbeResult probe_in_child(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  const Version v{st.st_dev,          st.st_ino,          st.st_size,         st.st_mtim.tv_sec,
                  st.st_mtim.tv_nsec, st.st_ctim.tv_sec,  st.st_ctim.tv_nsec, ends_hash(path, st.st_size)};
  {
    std::lock_guard<std::mutex> lock(probed_mutex);
    if (const auto it = probed.find(v); it != probed.end()) return it->second;
  }
  // a backstop only (the heap walk refuses the one hang known): 30 s and 1 s per 10 MB
  const unsigned seconds = 30 + static_cast<unsigned>(st.st_size / 10'000'000);
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw RunError(fmt::format("cannot check '{}': pipe: {}", path.string(), std::strerror(errno)));
  const pid_t pid = start_child(path, seconds, fds[1], fds[0]);
  if (pid < 0) {
    const int e = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw RunError(fmt::format("cannot check '{}': starting the checking process: {}", path.string(), std::strerror(e)));
  }
  ::close(fds[1]);
  std::string report;
  char buf[4096];
  for (;;) {
    const ssize_t k = ::read(fds[0], buf, sizeof buf);
    if (k > 0) {
      report.append(buf, static_cast<std::size_t>(k));
    } else if (k < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    ProbeResult r;
    std::istringstream lines(report);
    for (std::string line; std::getline(lines, line);)
      if (const auto tab = line.find('\t'); tab != std::string::npos) r.refused[line.substr(0, tab)] = line.substr(tab + 1);
    std::lock_guard<std::mutex> lock(probed_mutex);
    probed[v] = r;
    return r;
  }
  // killed from outside (the OOM killer, a hangup, a kill of the process group): no verdict
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGKILL || WTERMSIG(status) == SIGHUP ||
                              WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM))
    throw RunError(fmt::format("cannot check '{}': the checking process was killed by signal {} ({})", path.string(),
                               WTERMSIG(status), strsignal(WTERMSIG(status))));
  const std::string how =
      WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM
          ? fmt::format("did not finish in {} s", seconds)
      : WIFSIGNALED(status) ? fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)))
                            : fmt::format("stopped with exit status {}", WEXITSTATUS(status));
  throw InputError(fmt::format("'{}' is damaged: libhdf5, reading its metadata in a checking process, {} (the file "
                               "was not read here)",
                               path.string(), how));
}

}  // namespace lf
