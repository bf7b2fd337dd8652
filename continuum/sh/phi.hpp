#pragma once
// phi-functions of exponential integrators, phi_0(z) = e^z, phi_l(z) = (phi_{l-1}(z) -
// 1/(l-1)!) / z, and the ETDRK4 weights, evaluated stably for every real z.
// Near z = 0 the closed forms cancel catastrophically; there each function is the mean of
// its closed form over a circle of radius 1 around z (the Cauchy integral, discretised by
// the trapezoidal rule: Kassam & Trefethen, SIAM J. Sci. Comput. 26, 1214 (2005)), whose
// points stay >= 1/2 away from the cancellation. Away from 0 the closed form is accurate.
namespace lf::sh {

double phi1(double z);  // (e^z - 1)/z
double phi2(double z);  // (e^z - 1 - z)/z^2
double phi3(double z);  // (e^z - 1 - z - z^2/2)/z^3

// Cox-Matthews ETDRK4 weights in the Kassam-Trefethen form, per unit step (multiply by h):
//   f1 = phi1 - 3 phi2 + 4 phi3, f2 = phi2 - 2 phi3, f3 = 4 phi3 - phi2, q = phi1(z/2)/2.
struct Etdrk4Weights {
  double e, e2, q, f1, f2, f3;
};
Etdrk4Weights etdrk4_weights(double z);

}  // namespace lf::sh
