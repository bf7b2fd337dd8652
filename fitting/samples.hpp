#pragma once
// Raw samples of |a| for the maximum-likelihood fit, from
//   FILE.h5:DATASET   an HDF5 dataset (any shape, flattened): the particles' A_c(t), the
//                     SH solver's |a(t)|, a Langevin ensemble's final |a|;
//   FILE.h5:RE,IM     the modulus sqrt(RE^2 + IM^2) of a complex series stored as two
//                     datasets (the SH solver's a_re,a_im);
//   FILE.csv:COLUMN   a CSV column; FILE.csv alone takes the column "A_c", "a_abs", "r" or
//                     "A", or the only numeric column.
#include <string>
#include <vector>

namespace lf::fitting {

struct SampleSpec {
  std::string file, dataset;  // dataset empty: the CSV default column
};

SampleSpec parse_sample_spec(const std::string& spec);  // throws InputError
// Throws InputError if the file, the dataset or the column is missing. The values are not
// validated here (fit_samples does, naming the offending sample).
std::vector<double> load_samples(const SampleSpec& s);

}  // namespace lf::fitting
