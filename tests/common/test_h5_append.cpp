// H5Writer's update mode (issue 17): series appended along an unlimited axis across
// reopenings, fixed arrays overwritten in place, every array checksummed so that a byte
// changed on disk is refused on reading, naming the file and the dataset.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/h5.hpp"

namespace fs = std::filesystem;

namespace {
fs::path fresh(const char* name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove(p);
  return p;
}
}  // namespace

TEST(H5Append, SeriesGrowAcrossReopeningsAndKeepTheirRows) {
  const fs::path f = fresh("lf_test_h5_append.h5");
  {
    lf::H5Writer w(f, lf::H5Mode::Create);
    w.scale("x", {0.5, 1.5, 2.5}, "d", "column");
    w.append_scale("t", {0.0, 1.0}, "s", "time");
    w.append("n", {1, 2, 3, 4, 5, 6}, {"t", "x"}, "1", "counts", lf::H5Store::I64);
    w.commit();
  }
  {
    lf::H5Writer w(f, lf::H5Mode::Update);
    w.append_scale("t", {2.0}, "s", "time");
    w.append("n", {7, 8, 9}, {"t", "x"}, "1", "counts", lf::H5Store::I64);
    const auto lens = w.series_lengths();
    ASSERT_EQ(lens.size(), 2u);
    for (const auto& [name, len] : lens) EXPECT_EQ(len, 3u) << name;
    w.commit();
  }
  lf::H5Reader r(f);
  EXPECT_EQ(r.real("t"), (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(r.shape("n"), (std::vector<std::size_t>{3, 3}));
  EXPECT_EQ(r.integer("n"), (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(r.attr_string("/n", "units"), "1");
}

TEST(H5Append, TruncateCutsASeriesBackToACheckpointLength) {
  const fs::path f = fresh("lf_test_h5_truncate.h5");
  {
    lf::H5Writer w(f, lf::H5Mode::Create);
    w.append_scale("t", {0, 1, 2, 3}, "s", "time");
    w.truncate("/t", 2);
    w.append_scale("t", {9}, "s", "time");
    w.commit();
  }
  EXPECT_EQ(lf::H5Reader(f).real("t"), (std::vector<double>{0, 1, 9}));
}

TEST(H5Append, SameShapeIsOverwrittenInPlaceOtherShapeReplaced) {
  const fs::path f = fresh("lf_test_h5_overwrite.h5");
  std::uintmax_t size_after_first = 0;
  {
    lf::H5Writer w(f, lf::H5Mode::Create);
    w.dimension("i", 1000);
    std::vector<double> v(1000, 1.0);
    w.dataset("a", v, {"i"}, "", "a");
    w.flush();
    size_after_first = fs::file_size(w.partial_path());
    for (int k = 0; k < 20; ++k) {  // 20 rewrites: the file must not grow by 20 copies
      v.assign(1000, static_cast<double>(k));
      w.dataset("a", v, {"i"}, "", "a");
    }
    w.dimension("j", 3);
    w.dataset("b", std::vector<double>{1, 2, 3}, {"j"}, "", "b");
    w.dimension("j2", 2);
    w.dataset("b", std::vector<double>{4, 5}, {"j2"}, "", "b");  // another shape: replaced
    w.commit();
  }
  EXPECT_LT(fs::file_size(f), size_after_first + 4 * 8000);
  lf::H5Reader r(f);
  EXPECT_EQ(r.real("a"), std::vector<double>(1000, 19.0));
  EXPECT_EQ(r.real("b"), (std::vector<double>{4, 5}));
}

TEST(H5Append, AByteChangedOnDiskFailsTheChecksumAndNamesTheDataset) {
  const fs::path f = fresh("lf_test_h5_flip.h5");
  std::vector<double> v(4000);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = 0.001 * static_cast<double>(k * k % 977);
  {
    lf::H5Writer w(f);
    w.dimension("i", v.size());
    w.dataset("group/x", v, {"/i"}, "d", "x");
    w.commit();
  }
  // where the chunk lies, from the HDF5 library itself
  haddr_t at = 0;
  hsize_t bytes = 0;
  {
    hid_t file = H5Fopen(f.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = H5Dopen2(file, "/group/x", H5P_DEFAULT);
    hsize_t offset[1] = {0};
    unsigned mask = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(d, offset, &mask, &at, &bytes), 0);
    H5Dclose(d);
    H5Fclose(file);
  }
  ASSERT_GT(bytes, 16u);
  {
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(static_cast<std::streamoff>(at + bytes / 2));
    char c = 0;
    io.read(&c, 1);
    c = static_cast<char>(c ^ 0x04);
    io.seekp(static_cast<std::streamoff>(at + bytes / 2));
    io.write(&c, 1);
  }
  lf::H5Reader r(f);
  try {
    (void)r.real("/group/x");
    FAIL() << "a damaged chunk was read as values";
  } catch (const lf::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("lf_test_h5_flip.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("/group/x"), std::string::npos) << m;
    EXPECT_NE(m.find("damaged"), std::string::npos) << m;
  }
}

// A run file (H5Mode::Create) is written as NAME.partial until it holds something whole:
// a process killed before then leaves no NAME to be read as a damaged run (a sweep point
// stopped before HDF5 wrote its first metadata left an 8 KB RUN.h5 that no reader could
// open, and the sweep failed that point at every restart). publish() renames it in place;
// the writes after it go to the published file.
TEST(H5Append, ACreatedFileAppearsUnderItsNameOnlyWhenPublished) {
  const fs::path f = fresh("lf_test_h5_publish.h5");
  const fs::path partial = fs::path(f.string() + ".partial");
  fs::remove(partial);
  {
    lf::H5Writer w(f, lf::H5Mode::Create);
    w.append_scale("t", {0.0, 1.0}, "s", "time");
    w.flush();
    EXPECT_FALSE(fs::exists(f));
    EXPECT_TRUE(fs::exists(partial));
    // destroyed without publish or commit: as a killed process leaves it
  }
  EXPECT_FALSE(fs::exists(f));
  {
    lf::H5Writer w(f, lf::H5Mode::Create);  // starts afresh over the stale .partial
    w.append_scale("t", {0.0, 1.0}, "s", "time");
    w.publish();
    EXPECT_TRUE(fs::exists(f));
    EXPECT_FALSE(fs::exists(partial));
    EXPECT_EQ(w.partial_path(), f);
    w.append_scale("t", {2.0}, "s", "time");
    w.publish();  // once only: nothing happens
    w.commit();
  }
  EXPECT_EQ(lf::H5Reader(f).real("t"), (std::vector<double>{0, 1, 2}));
  // Update of a missing file creates it the same way
  fs::remove(f);
  {
    lf::H5Writer w(f, lf::H5Mode::Update);
    w.append_scale("t", {5.0}, "s", "time");
    EXPECT_FALSE(fs::exists(f));
    w.commit();
  }
  EXPECT_EQ(lf::H5Reader(f).real("t"), (std::vector<double>{5}));
  EXPECT_FALSE(fs::exists(partial));
}
