// The fidelity table's rule (within two combined errors) on hand-built cases whose verdicts
// follow from the arithmetic alone, the paper's values as the paper states them, and the
// table built from a hand-made report: one row per stated quantity, with the box taken from
// l_x (50 narrow, 400 wide, anything else not compared).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "fitting/report/fidelity.hpp"
#include "fitting/report/paper_values.hpp"

using namespace lf::fitting::report;
using nlohmann::json;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const json& find(const json& rows, const std::string& quantity, const std::string& sweep) {
  for (const auto& r : rows)
    if (r["quantity"] == quantity && r["sweep"] == sweep) return r;
  static const json none;
  ADD_FAILURE() << "no row " << quantity << " for '" << sweep << "' in " << rows.dump(1);
  return none;
}
}  // namespace

TEST(Fidelity, TwoCombinedErrors) {
  // paper 33.4 +- 0.1, ours +- 0.05: two combined errors = 2 sqrt(0.0125) = 0.2236
  EXPECT_EQ(judge(33.6, 0.05, 33.4, 0.1), Verdict::Agrees);
  EXPECT_EQ(judge(33.2, 0.05, 33.4, 0.1), Verdict::Agrees);
  EXPECT_EQ(judge(33.7, 0.05, 33.4, 0.1), Verdict::Disagrees);
  EXPECT_EQ(judge(33.1, 0.05, 33.4, 0.1), Verdict::Disagrees);
  // a paper value without a stated error: ours' error alone (2 x 1 = 2 around 50)
  EXPECT_EQ(judge(52.0, 1.0, 50.0, kNaN), Verdict::Agrees);
  EXPECT_EQ(judge(52.5, 1.0, 50.0, kNaN), Verdict::Disagrees);
  // ours without an error, or without a value: not judged
  EXPECT_EQ(judge(33.4, kNaN, 33.4, 0.1), Verdict::NotJudged);
  EXPECT_EQ(judge(kNaN, 0.1, 33.4, 0.1), Verdict::NotJudged);
  EXPECT_EQ(judge(33.4, -1.0, 33.4, 0.1), Verdict::NotJudged);
}

TEST(Fidelity, PaperValuesAsThePaperStatesThem) {
  EXPECT_EQ(paper_value("omega_c", "narrow", "ebc")->value, 33.4);
  EXPECT_EQ(paper_value("omega_c", "narrow", "dbc")->value, 32.9);
  EXPECT_EQ(paper_value("delta_omega", "narrow", "dbc")->value, 0.26);
  // the wide box's values hold for every boundary
  EXPECT_EQ(paper_value("omega_c", "wide", "pbc")->value, 33.0);
  EXPECT_EQ(paper_value("delta_omega", "wide", "dbc")->error, 0.02);
  EXPECT_EQ(paper_value("sigma", "narrow", "ebc")->error, 1e-5);
  EXPECT_EQ(paper_value("sigma", "wide", "ebc")->value, 1e-3);
  EXPECT_EQ(paper_value("sigma", "narrow", "dbc"), nullptr);  // the paper states none
  EXPECT_TRUE(std::isnan(paper_value("eta", "narrow", "ebc")->error));
  EXPECT_EQ(paper_value("n_c", "wide", "")->value, 8.0);
  EXPECT_EQ(paper_box(50.0), "narrow");
  EXPECT_EQ(paper_box(400.0), "wide");
  EXPECT_EQ(paper_box(20.0), "");
}

TEST(Fidelity, TableFromAHandMadeReport) {
  const json d = {
      {"sweeps",
       {{{"label", "n [ebc]"}, {"boundary", "ebc"}, {"lx", 50.0}, {"omega_c", 33.5}, {"omega_c_err", 0.05},
         {"delta_omega", 0.5}, {"delta_omega_err", 0.07}, {"lambda_c", 50.0}, {"lambda_c_err", 2.0},
         {"lambda_eps", 0.01}},
        {{"label", "n [dbc]"}, {"boundary", "dbc"}, {"lx", 50.0}, {"omega_c", 33.45}, {"omega_c_err", 0.05}},
        {{"label", "w [pbc]"}, {"boundary", "pbc"}, {"lx", 400.0}, {"omega_c", 33.05}, {"omega_c_err", 0.1}},
        {{"label", "w [ebc]"}, {"boundary", "ebc"}, {"lx", 400.0}, {"omega_c", 32.75}, {"omega_c_err", 0.25},
         {"delta_omega", 0.45}, {"delta_omega_err", 0.35}, {"delta_omega_is_bound", true}},
        {{"label", "tiny [ebc]"}, {"boundary", "ebc"}, {"lx", 20.0}, {"omega_c", 36.0}, {"omega_c_err", 0.1}}}},
      {"tau_fits", json::array({json{{"label", "n [ebc]"}, {"xi", 0.48}, {"xi_err", 0.06}}})},
      {"amplitude_fits",
       json::array({json{{"label", "n [ebc]"},
                         {"free_scale", false},
                         {"result",
                          {{"preferred", "cubic"},
                           {"cubic", {{"eta", 1.1e-4}, {"eta_err", 2e-5}}},
                           {"quintic", {{"sigma", 9e-4}, {"sigma_err", 1e-4}}}}}},
                    json{{"label", "n [ebc] (free scale a = s A_c)"},
                         {"free_scale", true},
                         {"result", {{"quintic", {{"sigma", 6.1e-4}, {"sigma_err", 2e-5}, {"scale", 20.0}}}}}}})}};
  const json rows = fidelity_table(d, "narrow");
  // omega_c narrow EBC: |33.5 - 33.4| = 0.1 <= 2 sqrt(0.05^2 + 0.1^2) = 0.224
  EXPECT_EQ(find(rows, "omega_c", "n [ebc]")["agrees"], "yes");
  // delta omega: |0.5 - 0.22| = 0.28 > 2 sqrt(0.07^2 + 0.01^2) = 0.141
  EXPECT_EQ(find(rows, "delta_omega", "n [ebc]")["agrees"], "no");
  // xi: |0.48 - 0.59| = 0.11 <= 2 sqrt(0.06^2 + 0.02^2) = 0.126
  EXPECT_EQ(find(rows, "xi", "n [ebc]")["agrees"], "yes");
  // sigma: |9e-4 - 6e-4| = 3e-4 > 2 sqrt(1e-4^2 + 1e-5^2) = 2.01e-4
  EXPECT_EQ(find(rows, "sigma", "n [ebc]")["agrees"], "no");
  // the free-scale fit's sigma, against the same paper value: |6.1e-4 - 6e-4| = 1e-5 <=
  // 2 sqrt(2e-5^2 + 1e-5^2) = 4.5e-5; the paper-convention row is unchanged
  const json& fs = find(rows, "sigma (free scale)", "n [ebc]");
  EXPECT_EQ(fs["agrees"], "yes");
  EXPECT_DOUBLE_EQ(fs["paper"].get<double>(), 6e-4);
  EXPECT_NE(fs["note"].get<std::string>().find("s = 20"), std::string::npos) << fs.dump();
  // eta: no paper error, |1.1e-4 - 1e-4| = 1e-5 <= 2 x 2e-5
  EXPECT_EQ(find(rows, "eta", "n [ebc]")["agrees"], "yes");
  EXPECT_EQ(find(rows, "preferred model", "n [ebc]")["agrees"], "no");
  EXPECT_EQ(find(rows, "lambda_c", "n [ebc]")["agrees"], "yes");
  // n_c = 2 l_x / lambda_c = 2 +- 0.08
  EXPECT_DOUBLE_EQ(find(rows, "n_c", "n [ebc]")["ours"].get<double>(), 2.0);
  EXPECT_EQ(find(rows, "n_c", "n [ebc]")["agrees"], "yes");
  // DBC: |33.45 - 32.9| = 0.55 > 0.224
  EXPECT_EQ(find(rows, "omega_c", "n [dbc]")["agrees"], "no");
  // the paper's DBC-earlier ordering: ours 33.5 - 33.45 = 0.05 +- 0.071 against 0.5 +- 0.141:
  // |0.45| > 2 sqrt(0.071^2 + 0.141^2) = 0.316
  EXPECT_EQ(find(rows, "omega_c(EBC) - omega_c(DBC)", "")["agrees"], "no");
  // wide, any boundary: |33.05 - 33.0| <= 2 sqrt(0.1^2 + 0.1^2)
  const json& w = find(rows, "omega_c", "w [pbc]");
  EXPECT_EQ(w["box"], "wide");
  EXPECT_EQ(w["agrees"], "yes");
  // a step between two sweep points bounds delta omega (<= 0.45) without measuring it: the
  // rule would call 0.45 +- 0.35 "agrees" with 0.29; a bound is not judged, and the note
  // says the paper's 0.29 lies within it
  const json& step = find(rows, "delta_omega", "w [ebc]");
  EXPECT_EQ(step["agrees"], "not judged");
  EXPECT_DOUBLE_EQ(step["ours"].get<double>(), 0.45);
  EXPECT_TRUE(step["ours_err"].is_null());
  EXPECT_NE(step["note"].get<std::string>().find("upper bound"), std::string::npos) << step.dump();
  EXPECT_NE(step["note"].get<std::string>().find("lies within it"), std::string::npos) << step.dump();
  // its omega_c is judged by the rule: |32.75 - 33.0| = 0.25 <= 2 sqrt(0.25^2 + 0.1^2) = 0.539
  EXPECT_EQ(find(rows, "omega_c", "w [ebc]")["agrees"], "yes");
  // l_x = 20 is neither of the paper's boxes: one row saying so, nothing compared
  const json& tiny = find(rows, "box", "tiny [ebc]");
  EXPECT_EQ(tiny["agrees"], "not judged");
  for (const auto& r : rows) EXPECT_FALSE(r["sweep"] == "tiny [ebc]" && r["quantity"] == "omega_c") << r.dump();
  // the CSV: one header and one line per row, notes with commas quoted
  const std::string csv = fidelity_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "quantity,box,boundary,sweep,paper,paper_err,ours,ours_err,agrees,note");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), rows.size() + 1);
  EXPECT_NE(csv.find(",\"ebc, dbc\","), std::string::npos) << csv;
}

TEST(Fidelity, LambdaSigmaSlopeIsJudgedByItsSign) {
  // the paper states a linear growth of lambda_c with Sigma, no slope: "yes" when the fitted
  // slope is positive by two of its errors
  json d;
  d["sweeps"] = json::array();
  d["lambda_sigma"] = json::array({{{"sweep", "wide"}, {"branch", "ebc"}, {"lx", 400.0},
                                    {"fit", {{"a", 1.0}, {"b", 0.5}, {"b_err", 0.2}, {"n", 5}}}},
                                   {{"sweep", "wide"}, {"branch", "pbc"}, {"lx", 400.0},
                                    {"fit", {{"a", 1.0}, {"b", 0.3}, {"b_err", 0.2}, {"n", 5}}}},
                                   {{"sweep", "wide"}, {"branch", "dbc"}, {"lx", 400.0},
                                    {"fit", {{"error", "2 point(s) above threshold"}}}}});
  const json rows = fidelity_table(d, "narrow");
  EXPECT_EQ(find(rows, "d lambda_c / d Sigma", "wide [ebc]")["agrees"], "yes");   // 0.5 - 0.4 > 0
  EXPECT_EQ(find(rows, "d lambda_c / d Sigma", "wide [pbc]")["agrees"], "no");    // 0.3 - 0.4 < 0
  EXPECT_EQ(find(rows, "d lambda_c / d Sigma", "wide [dbc]")["agrees"], "not judged");
  EXPECT_EQ(find(rows, "d lambda_c / d Sigma", "wide [ebc]")["box"], "wide");
}

TEST(Fidelity, OrderingsTakeEachBoundarysFirstSweep) {
  // a continuation sweep's branch of the same boundary, listed after the plain sweep, must not
  // replace it in omega_c(PBC) - omega_c(EBC)
  json d;
  d["sweeps"] = json::array({{{"label", "n [ebc]"}, {"boundary", "ebc"}, {"lx", 50.0}, {"omega_c", 33.2}, {"omega_c_err", 0.1}},
                             {{"label", "n [pbc]"}, {"boundary", "pbc"}, {"lx", 50.0}, {"omega_c", 34.4}, {"omega_c_err", 0.1}},
                             {{"label", "c [ebc up]"}, {"boundary", "ebc"}, {"lx", 50.0}, {"omega_c", 33.8}, {"omega_c_err", 0.25}}});
  const json rows = fidelity_table(d, "narrow");
  const json& r = find(rows, "omega_c(PBC) - omega_c(EBC)", "");
  EXPECT_NEAR(r["ours"].get<double>(), 34.4 - 33.2, 1e-12);
  EXPECT_NEAR(r["ours_err"].get<double>(), std::hypot(0.1, 0.1), 1e-12);
}
