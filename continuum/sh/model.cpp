#include "continuum/sh/model.hpp"

namespace lf::sh {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void cube_times(const double* w, double* out, std::size_t n, double c) {
  for (std::size_t j = 0; j < n; ++j) out[j] = c * w[j] * w[j] * w[j];
}

}  // namespace lf::sh
