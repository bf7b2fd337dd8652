// leidenfrost compare: the comparison report (docs/report.md). A thin layer over
// fitting/report: load the report file against its schema, build DIR/report.html.
#include <filesystem>

#include <spdlog/spdlog.h>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "fitting/report/report.hpp"
#include "fitting/report/scene_schema.hpp"

namespace lf::app {

namespace {

struct CompareCli {
  CommonOptions common;
  std::string report_file;
  std::string out;
  bool demo = false;
};

void run_compare(const CompareCli& o) {
  const auto& schema = fitting::report::report_schema();
  if (o.out.empty()) throw InputError("compare needs --out DIR");
  if (o.report_file.empty() && !o.demo)
    throw InputError("compare needs a report file (configs/reports/*.toml), or --demo");
  const Scene sc = o.report_file.empty() ? Scene::defaults(schema, o.common.sets)
                                         : Scene::load(schema, o.report_file, o.common.sets);
  const std::string label = o.report_file.empty() ? "the built-in demo scene" : o.report_file;
  const auto r = fitting::report::build_report(sc, o.out, label);
  spdlog::info("wrote {} ({} figure(s))", r.html.string(), r.figures.size());
  if (o.common.json) {
    nlohmann::json j;
    j["html"] = r.html.string();
    j["figures"] = r.figures;
    j["missing"] = r.data["missing"];
    j["amplitude_fits"] = nlohmann::json::array();
    for (const auto& f : r.data["amplitude_fits"])
      j["amplitude_fits"].push_back({{"label", f["label"]},
                                     {"result", f.value("result", nlohmann::json())},
                                     {"error", f.value("error", "")}});
    emit_json(j);
  } else {
    fmt::print("{}\n", r.html.string());
  }
}

}  // namespace

void register_compare(CLI::App& app) {
  auto o = std::make_shared<CompareCli>();
  auto* cmd = app.add_subcommand(
      "compare", "the comparison report: one self-contained HTML page from sweeps, continuum "
                 "runs and fits");
  cmd->add_option("report", o->report_file, "report file (configs/reports/*.toml)")
      ->type_name("REPORT.toml");
  cmd->add_option("--out", o->out, "output directory (report.html, report_data.json, figures/)")
      ->type_name("DIR");
  cmd->add_flag("--demo", o->demo,
                "without a report file: the built-in scene (no inputs; the exact P_s and "
                "<A_c>(eps) at the paper's parameters)");
  cmd->add_option("--set", o->common.sets, "override a report key: section.key=value (repeatable)")
      ->type_name("KEY=VALUE");
  add_common_options(cmd, o->common, /*scene=*/false);
  cmd->callback([o] { run_compare(*o); });
}

}  // namespace lf::app
