#pragma once
// The fidelity table: each of the paper's stated numbers (paper_values.hpp) beside ours, with
// a verdict by one stated rule (rule_text()). Built from the report's data (report_data.hpp):
// per sweep (one box, one boundary) omega_c, delta omega, xi, sigma, eta, the preferred
// model, lambda_c at threshold and n_c; across the sweeps of one box the paper's orderings
// (omega_c of PBC = of EBC, DBC earlier).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lf::fitting::report {

enum class Verdict { Agrees, Disagrees, NotJudged };
const char* verdict_name(Verdict v);  // "yes", "no", "not judged"

// |ours - paper| <= 2 sqrt(ours_err^2 + paper_err^2). A paper value without a stated error
// (NaN) counts its error as 0; ours without a finite error, or not finite, is not judged.
Verdict judge(double ours, double ours_err, double paper, double paper_err);
const char* rule_text();

// Rows as JSON objects: quantity, box, boundary, sweep, paper, paper_err, ours, ours_err,
// agrees ("yes", "no", "not judged"), note. `box_fallback` ("narrow" or "wide") is the box of
// sweeps whose summary has no lx column.
nlohmann::json fidelity_table(const nlohmann::json& report_data, const std::string& box_fallback);
// quantity,box,boundary,sweep,paper,paper_err,ours,ours_err,agrees,note
std::string fidelity_csv(const nlohmann::json& rows);

}  // namespace lf::fitting::report
