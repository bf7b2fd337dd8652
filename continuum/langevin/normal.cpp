#include "continuum/langevin/normal.hpp"

namespace lf::langevin {

namespace {
double f(double x) { return std::exp(-0.5 * x * x); }
double uniform_pos(std::uint64_t b) { return (static_cast<double>(b >> 11) + 1.0) * 0x1.0p-53; }
}  // namespace

ZigguratTables::ZigguratTables() {
  // Layers of equal area V under f(x) = exp(-x^2/2) (unnormalised): x[i+1] solves
  // x[i] (f(x[i+1]) - f(x[i])) = V.
  x[0] = kV / f(kR);
  x[1] = kR;
  for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(kV / x[i] + f(x[i])));
  x[kLayers] = 0.0;
  for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  for (int i = 0; i <= kLayers; ++i) fx[i] = f(x[i]);
}

const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables t;
  return t;
}

namespace detail {
// The ~1% of draws outside the rectangles: the base layer's tail or a wedge.
double ziggurat_slow(std::uint64_t bits, std::uint64_t (*draw)(void*), void* gen) {
  const ZigguratTables& t = ziggurat_tables();
  for (;;) {
    const int i = static_cast<int>(bits & 0xFF);
    const double u = static_cast<double>(static_cast<std::int64_t>(bits) >> 11) * 0x1.0p-52;
    if (std::fabs(u) < t.ratio[i]) return u * t.x[i];
    if (i == 0) {
      // Tail beyond R (Marsaglia 1964): exact.
      double xt, yt;
      do {
        xt = -std::log(uniform_pos(draw(gen))) / ZigguratTables::kR;
        yt = -std::log(uniform_pos(draw(gen)));
      } while (2.0 * yt < xt * xt);
      return u < 0 ? -(ZigguratTables::kR + xt) : ZigguratTables::kR + xt;
    }
    // Wedge of layer i: X uniform in the layer's width, y uniform in [f(x[i]), f(x[i+1])].
    const double X = u * t.x[i];
    const double y = t.fx[i] + uniform_pos(draw(gen)) * (t.fx[i + 1] - t.fx[i]);
    if (y < f(X)) return X;
    bits = draw(gen);
  }
}
}  // namespace detail

}  // namespace lf::langevin
