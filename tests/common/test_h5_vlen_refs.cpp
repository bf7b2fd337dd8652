// check_vlen_references (common/h5_heap_check.hpp): the stored references of variable-length
// strings are checked against their global heap collection before libhdf5 follows them. The
// truth here is the file format itself: a reference is found in the file's bytes by its
// layout (4-byte length, 8-byte collection address, 4-byte object index; HDF5 file format
// specification, "Global Heap" and the variable-length datatype's stored form), found once
// only, and damaged there.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/h5.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kNote = "a note of thirty-seven characters....";  // 37 bytes: no other string is
const std::vector<std::string> kNames = {"alpha-of-nineteen..", "beta-of-twenty-one...", "gamma-of-23-characters."};

std::vector<unsigned char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_bytes(const fs::path& p, const std::vector<unsigned char>& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(b.data()),
                                                             static_cast<std::streamsize>(b.size()));
}

// A file as this program writes its text: a scalar UTF-8 attribute on the root group, a
// chunked 1-D dataset of three strings (stored uncompressed, so its references lie in the file
// as written), and a contiguous dataset of one.
void write_file(const fs::path& path) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  const hid_t one = H5Screate(H5S_SCALAR);
  const char* note = kNote.c_str();
  const hid_t a = H5Acreate2(file, "note", t, one, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, t, &note);
  H5Aclose(a);
  const hsize_t n = 3, chunk = 3;
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 1, &chunk);
  const char* v[3] = {kNames[0].c_str(), kNames[1].c_str(), kNames[2].c_str()};
  const hid_t d = H5Dcreate2(file, "names", t, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
  H5Dclose(d);
  const hid_t s = H5Dcreate2(file, "scene", t, one, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(s, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &note);
  H5Dclose(s);
  H5Pclose(dcpl);
  H5Sclose(sp);
  H5Sclose(one);
  H5Tclose(t);
  H5Fclose(file);
}

std::uint64_t le(const unsigned char* p, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// Offsets of every stored reference of `length` bytes into a collection found by its "GCOL"
// header, with the object index each names.
std::vector<std::pair<std::size_t, std::uint32_t>> references(const std::vector<unsigned char>& b,
                                                               std::uint32_t length) {
  std::vector<std::uint64_t> collections;
  for (std::size_t i = 0; i + 5 <= b.size(); ++i)
    if (std::memcmp(&b[i], "GCOL\1", 5) == 0) collections.push_back(i);
  std::vector<std::pair<std::size_t, std::uint32_t>> out;
  for (std::size_t i = 0; i + 16 <= b.size(); ++i) {
    if (le(&b[i], 4) != length) continue;
    for (const std::uint64_t c : collections)
      if (le(&b[i + 4], 8) == c) out.emplace_back(i, static_cast<std::uint32_t>(le(&b[i + 12], 4)));
  }
  return out;
}

void set_index(std::vector<unsigned char>& b, std::size_t at, std::uint32_t idx) {
  for (int k = 0; k < 4; ++k) b[at + 12 + k] = static_cast<unsigned char>(idx >> (8 * k));
}

template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// The intact file: each string's reference is where the format puts it (once), and reads back.
TEST(H5VlenReferences, IntactReferencesPass) {
  const fs::path path = fs::temp_directory_path() / "lf_test_h5_vlen_refs.h5";
  write_file(path);
  const auto b = bytes_of(path);
  EXPECT_EQ(references(b, static_cast<std::uint32_t>(kNote.size())).size(), 2u);  // the attribute, /scene
  for (const auto& s : kNames) EXPECT_EQ(references(b, static_cast<std::uint32_t>(s.size())).size(), 1u) << s;
  lf::H5Reader r(path);
  EXPECT_EQ(r.attr_string("/", "note"), kNote);
  EXPECT_EQ(r.text("/names"), kNames);
  EXPECT_EQ(r.string("/scene"), kNote);
  fs::remove(path);
}

// An object index past the collection's objects (libhdf5 reads past its table of them), and a
// length past the object's bytes, are refused with the file, the attribute or dataset and the
// element named; the other reads of the file go on.
TEST(H5VlenReferences, DamagedReferencesAreRefused) {
  const fs::path path = fs::temp_directory_path() / "lf_test_h5_vlen_refs_bad.h5";
  write_file(path);
  auto b = bytes_of(path);
  const auto second = references(b, static_cast<std::uint32_t>(kNames[1].size()));
  ASSERT_EQ(second.size(), 1u);
  set_index(b, second[0].first, 11327);
  // the attribute's reference and /scene's have the same length; damage both
  for (const auto& [at, idx] : references(b, static_cast<std::uint32_t>(kNote.size()))) set_index(b, at, 11327);
  write_bytes(path, b);
  {
    lf::H5Reader r(path);
    std::string m = refusal([&] { (void)r.attr_string("/", "note"); });
    EXPECT_NE(m.find(path.string()), std::string::npos) << m;
    EXPECT_NE(m.find("attribute 'note' of '/' is damaged"), std::string::npos) << m;
    EXPECT_NE(m.find("refers to object 11327"), std::string::npos) << m;
    m = refusal([&] { (void)r.text("/names"); });
    EXPECT_NE(m.find("dataset '/names' is damaged: element 1 refers to object 11327"), std::string::npos) << m;
    m = refusal([&] { (void)r.string("/scene"); });
    EXPECT_NE(m.find("dataset '/scene' is damaged"), std::string::npos) << m;
  }
  // a length longer than the object it names
  write_file(path);
  b = bytes_of(path);
  const auto first = references(b, static_cast<std::uint32_t>(kNames[0].size()));
  ASSERT_EQ(first.size(), 1u);
  b[first[0].first] = 200;
  write_bytes(path, b);
  lf::H5Reader r(path);
  const std::string m = refusal([&] { (void)r.text("/names"); });
  EXPECT_NE(m.find("element 0 claims 200 bytes"), std::string::npos) << m;
  EXPECT_EQ(r.attr_string("/", "note"), kNote);
  fs::remove(path);
}

// One string is read into one pointer: a dataset of three is refused, not written past it.
TEST(H5VlenReferences, OneStringReadOfSeveralIsRefused) {
  const fs::path path = fs::temp_directory_path() / "lf_test_h5_vlen_refs_many.h5";
  write_file(path);
  lf::H5Reader r(path);
  const std::string m = refusal([&] { (void)r.string("/names"); });
  EXPECT_NE(m.find("dataset '/names' holds 3 values"), std::string::npos) << m;
  fs::remove(path);
}

// The two fuzz inputs (mutated run files) whose checkpoint attribute names object 11 327 of a
// collection of 83: refused where the restore reads it, in this process (the probe's child
// meets no crash there, since the reads it makes are checked the same way).
TEST(H5VlenReferences, FuzzInputsAreRefusedAtTheRead) {
  for (const char* name : {"h5-vlen-attribute-index.h5", "h5-vlen-attribute-index-2.h5"}) {
    const fs::path file = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5" / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    lf::H5Reader r(file);
    const std::string m = refusal([&] { (void)r.attr_string("/checkpoint/int_scalars", "names"); });
    EXPECT_NE(m.find("attribute 'names' of '/checkpoint/int_scalars' is damaged"), std::string::npos) << m;
    EXPECT_NE(m.find("refers to object 11327 of the global heap collection at byte 136808"), std::string::npos) << m;
  }
}
