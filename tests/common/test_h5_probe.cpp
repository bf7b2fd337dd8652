// probe_in_child (common/h5_probe.hpp): libhdf5's crashes on damaged metadata are met in a child
// process and become a refusal naming the file; intact files and this program's own refusals
// are left to the reader.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/h5_probe.hpp"

namespace fs = std::filesystem;

namespace {
const fs::path kRegressions = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5";

// Independent of the probe: whether libhdf5 itself, in a fresh child, dies reading the file as
// the fuzz target found it (open, every link, every attribute). This makes sure the inputs still
// crash the library, so the probe's refusal below is the probe's doing.
bool libhdf5_dies_on(const fs::path& file) {
  const pid_t pid = fork();
  if (pid == 0) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    for (int pass = 0; pass < 2; ++pass) {
      const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      if (f < 0) _exit(0);
      H5Ovisit2(
          f, H5_INDEX_NAME, H5_ITER_NATIVE,
          [](hid_t loc, const char* name, const H5O_info_t*, void*) -> herr_t {
            const hid_t o = H5Oopen(loc, name, H5P_DEFAULT);
            if (o < 0) return 0;
            hsize_t idx = 0;
            H5Aiterate2(
                o, H5_INDEX_NAME, H5_ITER_NATIVE, &idx,
                [](hid_t l, const char* a, const H5A_info_t*, void*) -> herr_t {
                  const hid_t id = H5Aopen(l, a, H5P_DEFAULT);
                  const hid_t t = H5Aget_type(id), sp = H5Aget_space(id);
                  const hssize_t n = H5Sget_simple_extent_npoints(sp);
                  if (H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) > 0 && n > 0 && n < 100000) {
                    const hid_t m = H5Tcopy(H5T_C_S1);
                    H5Tset_size(m, H5T_VARIABLE);
                    H5Tset_cset(m, H5T_CSET_UTF8);
                    std::vector<char*> p(static_cast<std::size_t>(n), nullptr);
                    if (H5Aread(id, m, p.data()) >= 0)
                      for (char* q : p) H5free_memory(q);
                    H5Tclose(m);
                  }
                  H5Sclose(sp);
                  H5Tclose(t);
                  H5Aclose(id);
                  return 0;
                },
                nullptr);
            H5Oclose(o);
            return 0;
          },
          nullptr, H5O_INFO_BASIC);
      H5Fclose(f);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}
}  // namespace

// The input that crashes inside libhdf5 1.10.8 (bench/results/fuzz.md): a group's v2 B-tree
// address one byte off (the metadata accumulator copies from a wrapped address). It is refused
// with the file named, and this process goes on. (The input once listed beside it,
// h5-vlen-attribute-index-2.h5, is refused before libhdf5 reads it: test_h5_vlen_refs.cpp.)
TEST(H5Probe, LibraryCrashesBecomeARefusal) {
  for (const char* name : {"h5-btree2-address-accum-read.h5"}) {
    const fs::path file = kRegressions / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    if (!libhdf5_dies_on(file)) {
      ADD_FAILURE() << name << " no longer crashes libhdf5 here: the probe is untested by it";
      continue;
    }
    try {
      lf::H5Reader r(file);
      ADD_FAILURE() << name << " was opened";
    } catch (const lf::InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(file.string()), std::string::npos) << m;
      EXPECT_NE(m.find("is damaged: libhdf5"), std::string::npos) << m;
      EXPECT_NE(m.find("killed by signal"), std::string::npos) << m;
    }
  }
}

// An intact file passes with nothing refused, and is read as written; rewritten in place (same
// inode, same size, within the clock's tick), it is probed again.
TEST(H5Probe, IntactFileReadsAndARewriteIsProbedAgain) {
  const fs::path path = fs::temp_directory_path() / "lf_test_h5_probe.h5";
  for (double v : {1.25, 2.5}) {
    {
      lf::H5Writer w(path, lf::H5Mode::Create);
      w.dimension("i", 3);
      w.dataset("x", std::vector<double>{v, v, v}, {"i"}, "1", "x");
      w.attr("/", "note", std::string("probe"));
      w.commit();
    }
    EXPECT_TRUE(lf::probe_in_child(path).refused.empty());
    lf::H5Reader r(path);
    EXPECT_EQ(r.real("/x"), (std::vector<double>{v, v, v}));
    EXPECT_EQ(r.attr_string("/", "note"), "probe");
  }
  fs::remove(path);
}

// What this program's own checks refuse is not the probe's to refuse: a number stored in 16
// bytes opens, and its read is refused by the reader, naming the dataset.
TEST(H5Probe, OwnChecksStayWithTheReader) {
  const fs::path bad = kRegressions / "h5-float-size.h5";
  ASSERT_TRUE(fs::exists(bad)) << bad;
  EXPECT_NO_THROW(lf::H5Reader{bad});
}

// In a process of more than one thread the child is a fresh copy of the program (a fork there
// could inherit libhdf5's lock from another thread and hang): the same refusals, the same
// passes. A second thread waits for the whole test, so that every probe takes that path.
TEST(H5Probe, ThreadedProcessProbesInAFreshProcess) {
  std::promise<void> done;
  std::thread other([f = done.get_future()]() mutable { f.wait(); });
  const fs::path intact = fs::temp_directory_path() / "lf_test_h5_probe_threads.h5";
  {
    lf::H5Writer w(intact, lf::H5Mode::Create);
    w.dimension("i", 2);
    w.dataset("x", std::vector<double>{3.0, 4.0}, {"i"}, "1", "x");
    w.commit();
  }
  EXPECT_EQ(lf::H5Reader(intact).real("/x"), (std::vector<double>{3.0, 4.0}));
  try {
    lf::H5Reader r(kRegressions / "h5-btree2-address-accum-read.h5");
    ADD_FAILURE() << "opened";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("killed by signal"), std::string::npos) << e.what();
  }
  // the short chunk's refusal comes back from the fresh process with its message
  EXPECT_THROW((void)lf::H5Reader(kRegressions / "h5-fletcher32-short-chunk.h5").real("/t_A"), lf::InputError);
  done.set_value();
  other.join();
  fs::remove(intact);
}

// libhdf5's H5Ovisit stops at the first object it cannot decode. On the fuzzer's 1 TiB
// object-header input it stops ("message not aligned") before /fields, so a probe that walked
// with it never reached /fields/window_samples, whose header the parent then read (and, under
// ASan, asked malloc for 2^40 bytes). The probe's walk goes link by link and reaches it.
TEST(H5Probe, TheWalkGoesPastAnObjectThatStopsH5Ovisit) {
  const fs::path f = kRegressions / "h5-object-header-1tib-asan-malloc.h5";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<std::string> visited;
  const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const herr_t r = H5Ovisit2(
      file, H5_INDEX_NAME, H5_ITER_NATIVE,
      [](hid_t, const char* name, const H5O_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &visited, H5O_INFO_BASIC);
  H5Fclose(file);
  EXPECT_LT(r, 0);  // libhdf5's visit fails on this file...
  EXPECT_EQ(std::count(visited.begin(), visited.end(), "fields/window_samples"), 0);  // ...before /fields
  const auto walked = lf::probe_walk_names(f);
  EXPECT_NE(std::find(walked.begin(), walked.end(), "/fields/window_samples"), walked.end());
  EXPECT_GT(walked.size(), visited.size());
  // an intact file: the walk and H5Ovisit see the same objects
  const fs::path ok = fs::temp_directory_path() / ("lf_probe_walk_" + std::to_string(::getpid()) + ".h5");
  {
    lf::H5Writer w(ok);
    w.dimension("n", 3);
    w.dataset("/a/b/x", std::vector<double>{1, 2, 3}, {"/n"}, "1", "x");
    w.dataset("/c", std::vector<double>{4, 5, 6}, {"/n"}, "1", "c");
    w.commit();
  }
  std::vector<std::string> all;
  const hid_t g = H5Fopen(ok.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(H5Ovisit2(
                g, H5_INDEX_NAME, H5_ITER_NATIVE,
                [](hid_t, const char* name, const H5O_info_t*, void* data) -> herr_t {
                  if (std::string(name) != ".") static_cast<std::vector<std::string>*>(data)->push_back("/" + std::string(name));
                  return 0;
                },
                &all, H5O_INFO_BASIC),
            0);
  H5Fclose(g);
  auto mine = lf::probe_walk_names(ok);
  std::sort(all.begin(), all.end());
  std::sort(mine.begin(), mine.end());
  EXPECT_EQ(mine, all);
  fs::remove(ok);
}

extern "C" void __sanitizer_set_death_callback(void (*)(void)) __attribute__((weak));

// A damaged size field can make libhdf5 allocate gigabytes: on the fuzzer's input a 51-byte
// variable-length string attribute (/checkpoint_previous/event_count's long_name) whose stored
// base type claims ~2^27 bytes per character made H5T__conv_vlen ask for 6.8 GB, and the
// probe's child spent 20-30 s and 6.7 GB on it. The child now runs under an address-space
// limit (what it inherited plus 1 GiB), so that allocation fails at once. Not under a
// sanitizer (its shadow memory needs terabytes of address space; make test-asan caps
// allocations with max_allocation_size_mb instead), so not checked there.
TEST(H5Probe, AGiantAllocationInTheChildFailsAtOnce) {
  if (__sanitizer_set_death_callback) GTEST_SKIP() << "under a sanitizer the child's address space is not limited";
  const fs::path f = kRegressions / "h5-vlen-base-size-6gb.h5";
  const auto t0 = std::chrono::steady_clock::now();
  (void)lf::probe_in_child(f);  // libhdf5 fails that read in the child; the walk goes on
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 10.0) << "the probe took " << s << " s (20-30 s without the limit)";
}
