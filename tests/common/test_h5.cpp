#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"

#include <hdf5.h>

namespace fs = std::filesystem;

TEST(H5, PartialUntilCommitThenRenamed) {
  const fs::path dir = fs::temp_directory_path() / "lf_test_h5";
  fs::remove_all(dir);
  const fs::path f = dir / "sub" / "a.h5";
  {
    lf::H5Writer w(f);
    w.scale("r", {0.0, 0.5, 1.0}, "1", "radius");
    w.dataset("p", std::vector<double>{1.0, 2.0, 3.0}, {"r"}, "1", "density");
    EXPECT_TRUE(fs::exists(w.partial_path()));
    EXPECT_FALSE(fs::exists(f));
    w.commit();
  }
  EXPECT_TRUE(fs::exists(f));
  EXPECT_FALSE(fs::exists(dir / "sub" / "a.h5.partial"));
  lf::H5Reader r(f);
  EXPECT_EQ(r.real("p"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(r.attr_string("/p", "units"), "1");
}

TEST(H5, AbandonedWriterLeavesOnlyPartial) {
  const fs::path f = fs::temp_directory_path() / "lf_test_h5_abandon.h5";
  fs::remove(f);
  try {
    lf::H5Writer w(f);
    w.dimension("sample", 2);
    w.dataset("x", std::vector<double>{1.0, 2.0}, {"sample"}, "1", "x");
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(f));
  EXPECT_TRUE(fs::exists(fs::path(f.string() + ".partial")));
}

TEST(H5, TwoDimensionalAndProvenance) {
  const fs::path f = fs::temp_directory_path() / "lf_test_h5_2d.h5";
  lf::SceneSchema s("t");
  s.real("a.b", 1.5, 0, 10, "", "b");
  const lf::Scene sc = lf::Scene::defaults(s, {"a.b=2.5"});
  {
    lf::H5Writer w(f);
    w.scale("t", {0, 1}, "sqrt(d/g)", "time");
    w.scale("x", {0, 1, 2}, "d", "position");
    w.dataset("w", std::vector<double>{0, 1, 2, 3, 4, 5}, {"t", "x"}, "sqrt(gd)", "field");
    w.dataset("n", std::vector<std::int64_t>{7}, {}, "1", "count");
    lf::write_provenance(w, lf::Provenance::now(42), &sc);
    w.commit();
  }
  lf::H5Reader r(f);
  EXPECT_EQ(r.shape("w"), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(r.integer("n"), (std::vector<std::int64_t>{7}));
  EXPECT_EQ(r.attr_real("/", "seed"), 42.0);
  const lf::Scene back = lf::Scene::parse(s, lf::read_scene_text(f.string()), "from");
  EXPECT_EQ(back.real("a.b"), 2.5);
  EXPECT_THROW(r.real("missing"), lf::InputError);
}

TEST(H5, UnreadableInputIsAnInputError) {
  EXPECT_THROW(lf::H5Reader("/nonexistent/x.h5"), lf::InputError);
}

// libhdf5 converts numbers of any stored size, and a damaged size overran its buffer (the h5
// fuzz target's input tests/fuzz/regressions/h5/h5-float-size.h5). Numbers wider than 8 bytes
// (here x86's 16-byte long double) and non-scalar numeric attributes are refused by name.
TEST(H5, NumbersWiderThanEightBytesAreRefused) {
  const fs::path f = fs::temp_directory_path() / "lf_test_h5_wide.h5";
  {
    const hid_t file = H5Fcreate(f.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 3;
    const long double x[3] = {1, 2, 3};
    const double two[2] = {4, 5};
    const hsize_t m = 2;
    const hid_t sp = H5Screate_simple(1, &n, nullptr), sp2 = H5Screate_simple(1, &m, nullptr);
    ASSERT_EQ(H5Tget_size(H5T_NATIVE_LDOUBLE), 16u);
    const hid_t d = H5Dcreate2(file, "x", H5T_NATIVE_LDOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_LDOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x);
    const hid_t a = H5Acreate2(d, "pair", H5T_IEEE_F64LE, sp2, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, two);
    H5Aclose(a);
    H5Dclose(d);
    H5Sclose(sp);
    H5Sclose(sp2);
    H5Fclose(file);
  }
  lf::H5Reader r(f);
  try {
    (void)r.real("/x");
    ADD_FAILURE() << "a 16-byte float was read";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("16 bytes"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/x"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)r.integer("/x"), lf::InputError);
  EXPECT_THROW((void)r.rows_readable("/x", 2), lf::InputError);
  try {
    (void)r.attr_real("/x", "pair");
    ADD_FAILURE() << "two numbers were read into one";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'pair'"), std::string::npos) << e.what();
  }
}

// A compact dataset whose layout says fewer bytes than its shape needs made libhdf5 copy past
// its buffer (h5 fuzz target; the input as found). An intact compact dataset still reads.
TEST(H5, CompactDatasetShorterThanItsShapeIsRefused) {
  const fs::path bad = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5/h5-compact-short.h5";
  ASSERT_TRUE(fs::exists(bad)) << bad;
  lf::H5Reader r(bad);
  try {
    (void)r.real("/epsilon");
    ADD_FAILURE() << "read";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 24 bytes, it stores 0"), std::string::npos) << e.what();
  }

  const fs::path good = fs::temp_directory_path() / "lf_test_h5_compact.h5";
  {
    const hid_t file = H5Fcreate(good.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 3;
    const double x[3] = {1.5, 2.5, 3.5};
    const hid_t sp = H5Screate_simple(1, &n, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_layout(dcpl, H5D_COMPACT);
    const hid_t d = H5Dcreate2(file, "x", H5T_IEEE_F64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x);
    H5Dclose(d);
    H5Pclose(dcpl);
    H5Sclose(sp);
    H5Fclose(file);
  }
  lf::H5Reader g(good);
  EXPECT_EQ(g.real("/x"), (std::vector<double>{1.5, 2.5, 3.5}));
}

// libhdf5 1.10.8's Fletcher32 filter reads a chunk's checksum from its last 4 bytes without
// checking that it has 4: a chunk record of 1 byte (the h5 fuzz target's input, kept as
// h5-fletcher32-short-chunk.h5) made H5Dread read far past the buffer. Here the damage is made
// with libhdf5's own direct chunk write: chunk 1 of 3 stores 1 byte, the others their values
// and a true checksum (written by the filter), so only the short chunk can be the refusal.
TEST(H5, ChecksummedChunkShorterThanItsChecksumIsRefused) {
  const fs::path found = fs::path(LF_SOURCE_DIR) / "tests/fuzz/regressions/h5/h5-fletcher32-short-chunk.h5";
  ASSERT_TRUE(fs::exists(found)) << found;
  EXPECT_THROW((void)lf::H5Reader(found).real("/t_A"), lf::InputError);  // its 75 doubles in 1 byte

  const fs::path path = fs::temp_directory_path() / "lf_test_h5_short_chunk.h5";
  auto make = [&](bool damage) {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t n = 12, c = 4;
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = 0.5 * static_cast<double>(i);
    const hid_t sp = H5Screate_simple(1, &n, nullptr), dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, &c);
    H5Pset_fletcher32(dcpl);
    const hid_t d = H5Dcreate2(file, "x", H5T_IEEE_F64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
    if (damage) {
      const hsize_t at = 4;
      const unsigned char one = 0x2a;
      EXPECT_GE(H5Dwrite_chunk(d, H5P_DEFAULT, 0, &at, 1, &one), 0);
    }
    H5Dclose(d);
    H5Pclose(dcpl);
    H5Sclose(sp);
    H5Fclose(file);
    return x;
  };
  const auto x = make(false);
  EXPECT_EQ(lf::H5Reader(path).real("/x"), x);
  make(true);
  try {
    (void)lf::H5Reader(path).real("/x");
    ADD_FAILURE() << "the short chunk was read";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("dataset '/x'"), std::string::npos) << m;
    EXPECT_NE(m.find("chunk at (4) stores 1 bytes"), std::string::npos) << m;
  }
  fs::remove(path);
}

// A text attribute is read as one string into one pointer; an attribute of three (a damaged
// dataspace, or a file not this program's) is refused, not written past the pointer.
TEST(H5, TextAttributeOfSeveralStringsIsRefused) {
  const fs::path path = fs::temp_directory_path() / "lf_test_h5_attr_strings.h5";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);  // as this program writes them (libhdf5 converts no ASCII to UTF-8)
    const hsize_t n = 3;
    const hid_t sp = H5Screate_simple(1, &n, nullptr);
    const char* v[3] = {"a", "bb", "ccc"};
    const hid_t a = H5Acreate2(file, "names", t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, v);
    H5Aclose(a);
    const hid_t one = H5Screate(H5S_SCALAR);
    const hid_t b = H5Acreate2(file, "name", t, one, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(b, t, v);
    H5Aclose(b);
    H5Sclose(one);
    H5Sclose(sp);
    H5Tclose(t);
    H5Fclose(file);
  }
  lf::H5Reader r(path);
  EXPECT_EQ(r.attr_string("/", "name"), "a");
  try {
    (void)r.attr_string("/", "names");
    ADD_FAILURE() << "read";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds 3 values"), std::string::npos) << e.what();
  }
  fs::remove(path);
}
