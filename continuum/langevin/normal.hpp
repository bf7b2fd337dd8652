#pragma once
// Fast exact standard normals: the ziggurat of Marsaglia & Tsang (2000) with 256 layers, in
// Doornik's form (2005: the layer index and the uniform come from disjoint bits of one 64-bit
// draw, which removes the correlation of the original 32-bit version). About 99% of the draws
// cost one generator call, one table lookup and one multiply; the rest fall to the exact
// wedge or tail test, so the samples are exactly N(0,1) (up to 53-bit resolution).
//
// The bits come from any generator with next() -> uint64 (lf::Rng: xoshiro256++, one stream
// per realisation), so the ensemble does not depend on the thread count.
#include <cmath>
#include <cstdint>

namespace lf::langevin {

struct ZigguratTables {
  static constexpr int kLayers = 256;
  static constexpr double kR = 3.6541528853610088;  // start of the tail
  static constexpr double kV = 0.00492867323399;    // area of each layer
  double x[kLayers + 1];   // layer edges, x[0] = V/f(R) (base), x[1] = R, x[256] = 0
  double ratio[kLayers];   // x[i+1]/x[i]: the rectangle part of layer i
  double fx[kLayers + 1];  // f(x[i]) = exp(-x^2/2)
  ZigguratTables();
};

const ZigguratTables& ziggurat_tables();

namespace detail {
double ziggurat_slow(std::uint64_t bits, std::uint64_t (*draw)(void*), void* gen);
}

template <class Gen>
inline double ziggurat_normal(Gen& gen, const ZigguratTables& t) {
  const std::uint64_t bits = gen.next();
  const int i = static_cast<int>(bits & 0xFF);
  const double u = static_cast<double>(static_cast<std::int64_t>(bits) >> 11) * 0x1.0p-52;  // [-1, 1)
  if (std::fabs(u) < t.ratio[i]) [[likely]]
    return u * t.x[i];
  return detail::ziggurat_slow(
      bits, [](void* g) { return static_cast<Gen*>(g)->next(); }, &gen);
}

}  // namespace lf::langevin
