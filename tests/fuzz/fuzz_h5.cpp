// Fuzz target: every reader of the program's HDF5 inputs, on one file: `granular analyze`
// (RUN.h5), `--from` (its /scene), `--resume` (the checkpoint: the engine and the
// observers restored, as resume_run does after its size check), `compare` and `fit`
// (a sweep summary as a data table; an HDF5 sample spec).
#include <cstdint>

#include "common/h5.hpp"
#include "common/provenance.hpp"
#include "common/scene.hpp"
#include "fitting/data_table.hpp"
#include "fitting/samples.hpp"
#include "granular/analysis/run_analysis.hpp"
#include "granular/scene_limits.hpp"
#include "granular/scene_schema.hpp"
#include "granular/simulation.hpp"
#include "granular/standard_observers.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = lf::fuzz::scratch_file(data, size, ".h5");
  lf::fuzz::refused_or_read([&] { (void)lf::granular::analysis::analyze_run(file); });
  lf::fuzz::refused_or_read([&] {
    const std::string text = lf::read_scene_text(file.string());
    const lf::Scene scene = lf::Scene::parse(lf::granular::granular_schema(), text, file.string() + ":/scene", {});
    // the resume's own size check, with a memory limit that fits libFuzzer's 2 GB
    lf::granular::SceneLimits small;
    small.memory_bytes = 2e8;
    lf::granular::check_scene_limits(scene, small);
    lf::H5Reader in(file);
    lf::granular::Simulation sim(scene, in, "/checkpoint");
    for (auto& o : lf::granular::make_standard_observers(scene))
      if (in.exists("/checkpoint/observers/" + o->name())) o->restore(in, "/checkpoint/observers/" + o->name());
  });
  lf::fuzz::refused_or_read([&] { (void)lf::fitting::DataTable::from_hdf5(file); });
  lf::fuzz::refused_or_read([&] {
    (void)lf::fitting::load_samples(lf::fitting::parse_sample_spec(file.string() + ":/columns/vz"));
  });
  return 0;
}
