// Damaged global heaps behind variable-length strings (common/h5_heap_check.hpp): refused
// with the file and dataset named, and never a hang in libhdf5. The damage is made here by
// hand from the file format's layout of a global heap collection ("GCOL", version, 3 reserved
// bytes, 8-byte size; then objects: 2-byte index, 2-byte count, 4 reserved, 8-byte size,
// data rounded up to 8 bytes; index 0 is the free space, its size counting its header).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/h5.hpp"

#include <hdf5.h>

namespace fs = std::filesystem;

namespace {

std::vector<unsigned char> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spill(const fs::path& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}
std::uint64_t get(const std::vector<unsigned char>& b, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | b[at + i];
  return v;
}
void put(std::vector<unsigned char>& b, std::size_t at, int n, std::uint64_t v) {
  for (int i = 0; i < n; ++i) b[at + i] = static_cast<unsigned char>(v >> (8 * i));
}

struct Heap {
  std::size_t at = 0, size = 0;
  std::vector<std::pair<std::uint64_t, std::size_t>> objects;  // (index, offset of its header)
};
// The first collection in the file, found by its signature and walked by the layout above.
Heap first_heap(const std::vector<unsigned char>& b) {
  Heap h;
  for (std::size_t i = 0; i + 16 <= b.size(); ++i)
    if (std::memcmp(b.data() + i, "GCOL", 4) == 0 && b[i + 4] == 1) {
      h.at = i;
      break;
    }
  h.size = get(b, h.at + 8, 8);
  for (std::size_t p = 16; p + 16 <= h.size;) {
    const std::uint64_t idx = get(b, h.at + p, 2), size = get(b, h.at + p + 8, 8);
    h.objects.emplace_back(idx, p);
    if (idx == 0) break;
    p += 16 + (size + 7) / 8 * 8;
  }
  return h;
}

const std::string kScene(700, 'x');

fs::path written(const std::string& stem) {
  const fs::path f = fs::temp_directory_path() / (stem + ".h5");
  fs::remove(f);
  lf::H5Writer w(f);
  w.string_dataset("/scene", kScene, "the scene");
  w.dimension("point", 3);
  w.text_dataset("/boundary", {"ebc", "pbc", "dbc"}, "point", "x boundary");
  w.commit();
  return f;
}

// Runs the read off the test's thread: a hang fails the test (and ends the process, since a
// thread stuck inside libhdf5 cannot be stopped) instead of waiting for ctest's timeout.
template <class F>
void expect_refused_in_time(F read, const std::string& dataset) {
  auto fut = std::async(std::launch::async, [&] {
    try {
      read();
    } catch (const lf::InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  });
  if (fut.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "reading " << dataset << " did not return within 20 s";
    std::fflush(nullptr);
    std::_Exit(1);
  }
  const std::string msg = fut.get();
  EXPECT_NE(msg.find("damaged"), std::string::npos) << msg;
  EXPECT_NE(msg.find(dataset), std::string::npos) << msg;
}

}  // namespace

TEST(H5Heap, IntactFileReads) {
  const fs::path f = written("lf_heap_intact");
  lf::H5Reader r(f);
  EXPECT_EQ(r.string("/scene"), kScene);
  EXPECT_EQ(r.text("/boundary"), (std::vector<std::string>{"ebc", "pbc", "dbc"}));
  const Heap h = first_heap(slurp(f));
  ASSERT_GT(h.at, 0u);
  ASSERT_FALSE(h.objects.empty());
  EXPECT_EQ(h.objects.back().first, 0u) << "a small collection ends in free space";
}

// The fuzzer's hang: the free-space object's size set to 0, so libhdf5's walk never advances.
TEST(H5Heap, ZeroSizedFreeSpaceIsRefusedNotAHang) {
  const fs::path f = written("lf_heap_zero_free");
  auto b = slurp(f);
  const Heap h = first_heap(b);
  ASSERT_EQ(h.objects.back().first, 0u);
  put(b, h.at + h.objects.back().second + 8, 8, 0);
  spill(f, b);
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.string("/scene"); }, "/scene");
}

TEST(H5Heap, TextColumnOnZeroSizedFreeSpaceIsRefused) {
  const fs::path f = written("lf_heap_zero_free_text");
  auto b = slurp(f);
  const Heap h = first_heap(b);
  put(b, h.at + h.objects.back().second + 8, 8, 0);
  spill(f, b);
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.text("/boundary"); }, "/boundary");
}

TEST(H5Heap, CollectionLargerThanTheFileIsRefused) {
  const fs::path f = written("lf_heap_huge");
  auto b = slurp(f);
  const Heap h = first_heap(b);
  put(b, h.at + 8, 8, std::uint64_t{1} << 40);
  spill(f, b);
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.string("/scene"); }, "/scene");
}

TEST(H5Heap, ObjectShorterThanItsReferenceIsRefused) {
  const fs::path f = written("lf_heap_short");
  auto b = slurp(f);
  const Heap h = first_heap(b);
  bool done = false;
  for (auto [idx, p] : h.objects)
    if (idx > 0 && get(b, h.at + p + 8, 8) == kScene.size()) {
      put(b, h.at + p + 8, 8, 8);  // the scene's object now says 8 bytes
      done = true;
    }
  ASSERT_TRUE(done) << "the scene's heap object was not found";
  spill(f, b);
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.string("/scene"); }, "/scene");
}

// The input libFuzzer saved (issue 17, bench/results/fuzz.md), as found.
TEST(H5Heap, FuzzerTimeoutInputIsRefused) {
  const fs::path f = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5/h5-timeout-scene-string.h5";
  ASSERT_TRUE(fs::exists(f)) << f;
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.string("/scene"); }, "/scene");
}

// A fixed-length string holds its bytes in place: the check leaves it to libhdf5.
TEST(H5Heap, FixedLengthStringIsNotTakenForHeapReferences) {
  const fs::path f = fs::temp_directory_path() / "lf_heap_fixed.h5";
  fs::remove(f);
  {
    const hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t t = H5Tcopy(H5T_C_S1);
    // 32 bytes that, read as a reference, would name a missing collection far past the file
    const std::string text("xxxx\xff\xff\xff\xff\xff\xff\x00\x00zzzzzzzzzzzzzzzzzzzz", 32);
    H5Tset_size(t, text.size());
    const hid_t sp = H5Screate(H5S_SCALAR);
    const hid_t d = H5Dcreate2(file, "scene", t, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(d);
    H5Sclose(sp);
    H5Tclose(t);
    H5Fclose(file);
  }
  lf::H5Reader r(f);
  try {
    (void)r.string("/scene");  // libhdf5 may refuse the fixed-to-variable conversion: not damage
  } catch (const lf::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("damaged"), std::string::npos) << e.what();
  }
}

// The same hang through an attribute, whose heap references libhdf5 does not locate: every
// collection of the file is walked before the first variable-length attribute is read.
TEST(H5Heap, AttributeOnZeroSizedFreeSpaceIsRefused) {
  const fs::path f = fs::temp_directory_path() / "lf_heap_attr.h5";
  fs::remove(f);
  {
    lf::H5Writer w(f);
    w.dimension("n", 2);
    w.dataset("/x", std::vector<double>{1.0, 2.0}, {"n"}, "1", "a number");  // units: a string attribute
    w.attr("/x", "names", "a b c");
    w.commit();
  }
  {
    lf::H5Reader r(f);
    EXPECT_EQ(r.attr_string("/x", "names"), "a b c");
  }
  auto b = slurp(f);
  const Heap h = first_heap(b);
  ASSERT_GT(h.at, 0u);
  ASSERT_EQ(h.objects.back().first, 0u);
  put(b, h.at + h.objects.back().second + 8, 8, 0);
  spill(f, b);
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.attr_string("/x", "names"); }, "attribute 'names' of '/x'");
}

// A collection header matched by chance inside numbers (its reserved bytes not zero) must not
// refuse a good file; its walk overruns, which libhdf5 would never meet.
TEST(H5Heap, ChanceHeaderInDataDoesNotRefuseAGoodFile) {
  const fs::path f = fs::temp_directory_path() / "lf_heap_chance.h5";
  fs::remove(f);
  const unsigned char fake[16] = {'G', 'C', 'O', 'L', 1, 7, 7, 7, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0x7f};
  {
    lf::H5Writer w(f);
    w.dimension("n", 2);
    w.dataset("/x", std::vector<double>{1.0, 2.0}, {"n"}, "1", "a number");
    w.attr("/x", "names", "a b c");
    w.commit();
  }
  {  // the bytes stored as they are: a contiguous, unfiltered dataset
    const hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hsize_t n = sizeof fake;
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(file, "raw", H5T_NATIVE_UCHAR, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, fake);
    H5Dclose(d);
    H5Sclose(sp);
    H5Fclose(file);
  }
  const auto b = slurp(f);
  ASSERT_NE(std::search(b.begin(), b.end(), std::begin(fake), std::end(fake)), b.end()) << "stored as written";
  lf::H5Reader r(f);
  EXPECT_EQ(r.attr_string("/x", "names"), "a b c");
}

// The input the replay driver kept (bench/results/fuzz.md): a checkpoint whose heap hangs
// libhdf5 when the `names` attribute of a checkpoint dataset is read. Its damaged collection
// (at byte 366 587, an object of size 0) holds the checkpoint's strings; the root group's
// attributes refer to another one, intact, and still read.
TEST(H5Heap, FuzzerAttributeTimeoutInputIsRefused) {
  const fs::path f = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5/h5-timeout-attribute-names.h5";
  ASSERT_TRUE(fs::exists(f)) << f;
  lf::H5Reader r(f);
  expect_refused_in_time([&] { (void)r.attr_string("/checkpoint/real_scalars", "names"); },
                         "attribute 'names' of '/checkpoint/real_scalars'");
  EXPECT_EQ(r.attr_string("/", "program"), "leidenfrost");
}
