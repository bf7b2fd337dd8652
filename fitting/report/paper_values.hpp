#pragma once
// The paper's stated numbers, each with the sentence it comes from, for the fidelity table
// (fidelity.hpp). Boxes: "narrow" (l_x = 50) and "wide" (l_x = 400); boundary "" means
// any boundary condition. error: the paper's stated error, NaN where it states none.
#include <string>
#include <vector>

namespace lf::fitting::report {

struct PaperValue {
  std::string quantity;  // "omega_c", "delta_omega", "xi", "sigma", "eta", "lambda_c", "n_c"
  std::string box;       // "narrow" or "wide"
  std::string boundary;  // "ebc", "pbc", "dbc", or "" (any)
  double value = 0, error = 0;
  std::string source;  // where the paper says it
};

const std::vector<PaperValue>& paper_values();
// The value for (quantity, box, boundary), a boundary-independent one if the paper states
// only that; nullptr when the paper gives none.
const PaperValue* paper_value(const std::string& quantity, const std::string& box, const std::string& boundary);

// "narrow" for l_x = 50, "wide" for l_x = 400 (the paper's two boxes), "" otherwise.
std::string paper_box(double lx);

}  // namespace lf::fitting::report
