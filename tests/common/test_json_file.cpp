// The program's own JSON files read back: a torn file (a write cut mid-way) is named in the
// error, or is "not there" for the lenient reader; a whole one reads as written.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "common/json_file.hpp"

namespace fs = std::filesystem;

TEST(JsonFile, WholeTornAndMissing) {
  const fs::path dir = fs::temp_directory_path() / "lf_test_json_file";
  fs::create_directories(dir);
  const fs::path whole = dir / "whole.json", torn = dir / "torn.json", none = dir / "none.json";
  fs::remove(none);
  std::ofstream(whole) << R"({"omega": 33.5, "branch": "ebc"})";
  std::ofstream(torn) << R"({"omega": 33.5, "bra)";
  EXPECT_EQ(lf::read_json_file(whole)["omega"].get<double>(), 33.5);
  EXPECT_EQ(lf::try_read_json_file(whole)->at("branch"), "ebc");
  try {
    (void)lf::read_json_file(torn);
    ADD_FAILURE() << "a torn file was read";
  } catch (const lf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(torn.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)lf::read_json_file(none), lf::InputError);
  EXPECT_FALSE(lf::try_read_json_file(torn).has_value());
  EXPECT_FALSE(lf::try_read_json_file(none).has_value());
  fs::remove_all(dir);
}
