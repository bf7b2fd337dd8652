// Fuzz target: the fit's inputs: a CSV data table (`fit --data`) and a sample spec with
// its CSV file (`fit --samples FILE.csv:COLUMN`). Input: the CSV text, then optionally a
// NUL byte and the column of the spec on the first line.
#include <cstdint>

#include "fitting/data_table.hpp"
#include "fitting/samples.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = lf::fuzz::document_and_sets(data, size);
  const std::string& text = input.first;
  const std::vector<std::string>& rest = input.second;
  lf::fuzz::refused_or_read([&] {
    const auto t = lf::fitting::DataTable::from_csv_text(text, "fuzz.csv");
    for (const auto& n : t.names()) {
      if (t.has(n)) (void)t.col(n);
      if (t.has_text(n)) (void)t.text(n);
    }
  });
  const auto csv = lf::fuzz::scratch_file(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), ".csv");
  lf::fuzz::refused_or_read([&] {
    const std::string spec = csv.string() + (rest.empty() ? "" : ":" + rest[0]);
    (void)lf::fitting::load_samples(lf::fitting::parse_sample_spec(spec));
  });
  lf::fuzz::refused_or_read([&] { (void)lf::fitting::parse_sample_spec(text); });
  return 0;
}
