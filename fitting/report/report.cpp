#include "fitting/report/report.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/error.hpp"
#include "common/provenance.hpp"
#include "common/text_file.hpp"
#include "fitting/report/fidelity.hpp"
#include "fitting/report/html.hpp"
#include "fitting/report/report_data.hpp"

namespace lf::fitting::report {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_atomic(const fs::path& p, const std::string& text) { write_text_atomic(p, text); }

int run_shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  if (rc == -1) return -1;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

}  // namespace

fs::path find_figure_script(const Scene& sc) {
  const std::string given = sc.str("report.script");
  if (!given.empty()) {
    if (!fs::is_regular_file(given))
      throw InputError(sc.origin() + ": report.script = '" + given + "' does not exist");
    return given;
  }
  std::vector<fs::path> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path bin = exe.parent_path();
    candidates = {bin / "../../scripts/report_figures.py", bin / "../scripts/report_figures.py",
                  bin / "../share/leidenfrost/report_figures.py"};
  }
  candidates.push_back(fs::current_path() / "scripts/report_figures.py");
  for (const auto& c : candidates)
    if (fs::is_regular_file(c)) return fs::weakly_canonical(c);
  throw RunError("cannot find scripts/report_figures.py next to the program or in the current "
                 "directory: set report.script in the report file");
}

ReportResult build_report(const Scene& sc, const fs::path& out_dir, const std::string& label) {
  // Environment first: nothing is written if the figures cannot be drawn.
  const std::string python = sc.str("report.python");
  const fs::path script = find_figure_script(sc);
  if (run_shell(shell_quote(python) + " -c 'import matplotlib, numpy' > /dev/null 2>&1") != 0)
    throw RunError(fmt::format(
        "the report needs matplotlib: '{}' cannot import matplotlib and numpy. Install Debian's "
        "python3-matplotlib and python3-numpy (scripts/install-deps.sh), or set report.python "
        "to a Python that has them",
        python));

  std::error_code ec;
  fs::create_directories(out_dir / "figures", ec);
  if (ec) throw InputError("cannot create output directory '" + out_dir.string() + "': " + ec.message());

  ReportResult res;
  res.data = gather_report_data(sc);
  res.data["report_file"] = label;
  res.data["provenance"] = to_json(Provenance::now(static_cast<std::uint64_t>(sc.integer("fit.seed"))));
  res.data["scene"] = sc.to_toml();
  const fs::path data_path = out_dir / "report_data.json";
  write_atomic(data_path, res.data.dump(1) + "\n");
  write_atomic(out_dir / "fidelity.csv", fidelity_csv(res.data.value("fidelity", nlohmann::json::array())));

  const fs::path figdir = out_dir / "figures";
  const fs::path list = figdir / "written.txt", err = figdir / "stderr.txt";
  const std::string cmd = fmt::format("{} {} {} {} > {} 2> {}", shell_quote(python),
                                      shell_quote(script.string()), shell_quote(data_path.string()),
                                      shell_quote(figdir.string()), shell_quote(list.string()),
                                      shell_quote(err.string()));
  spdlog::debug("running {}", cmd);
  const int rc = run_shell(cmd);
  if (rc != 0)
    throw RunError(fmt::format("the figure script {} failed (exit {}): {}", script.string(), rc,
                               read_file(err)));
  std::map<std::string, std::string> figs;
  std::istringstream names(read_file(list));
  for (std::string n; std::getline(names, n);) {
    if (n.empty()) continue;
    const fs::path png = figdir / (n + ".png");
    if (!fs::is_regular_file(png))
      throw RunError("the figure script listed " + n + " but wrote no " + png.string());
    figs[n] = read_file(png);
    res.figures.push_back(n);
  }
  fs::remove(list);
  fs::remove(err);
  res.html = out_dir / "report.html";
  write_atomic(res.html, render_html(res.data, figs));
  return res;
}

}  // namespace lf::fitting::report
