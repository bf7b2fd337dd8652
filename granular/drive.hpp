#pragma once
// The floor's motion z_f(t) and the prediction of sphere-floor contacts.
// A sphere of radius 1/2 with centre height z0 and velocity vz0 at time t0 flies as
// z(t) = z0 + vz0 (t - t0) - g (t - t0)^2 / 2; it touches the floor when z - 1/2 = z_f.
#include <cmath>
#include <memory>
#include <numbers>

#include "granular/box.hpp"
#include "granular/roots.hpp"

namespace lf::granular {

// Result of a contact search: a contact at time t, or (recheck) a horizon t up to which
// there is certainly none: search again from there. t = kNever: never.
struct FloorHit {
  double t = kNever;
  bool recheck = false;
};

class Drive {
 public:
  virtual ~Drive() = default;
  virtual double z(double t) const = 0;
  virtual double vz(double t) const = 0;
  virtual double z_max() const = 0;  // sup of z_f
  virtual double z_min() const = 0;  // inf of z_f
  // First contact at a time >= t0 (the sphere is at or above the floor at t0).
  virtual FloorHit next_contact(double t0, double z0, double vz0, double g) const = 0;
  // The same, or, for a sphere above the band [z_min, z_max] + 1/2 that the floor sweeps, a
  // recheck at its entry into the band: a sphere in the bed collides many times before it
  // can reach the floor, and the band entry is one square root where the search walks
  // half periods. Drives whose search is one root (the static floor) search at once.
  FloorHit bound_contact(double t0, double z0, double vz0, double g) const {
    if (!search_walks()) return next_contact(t0, z0, vz0, g);
    const double ts = band_entry(t0, z0, vz0, g, z_max());
    if (ts == kNever) return {};
    if (ts > t0) return {ts, true};
    return next_contact(t0, z0, vz0, g);
  }
  // Whether next_contact() costs more than the band entry (see bound_contact()).
  virtual bool search_walks() const { return true; }

 protected:
  // Time >= t0 at which the sphere descends to z_f + 1/2 could first be z_max: contacts
  // cannot come before it. Returns t0 if the sphere is already that low.
  static double band_entry(double t0, double z0, double vz0, double g, double zmax) {
    const double c = z0 - 0.5 - zmax;
    if (c <= 0.0) return t0;
    const double tau = entering_root(c, vz0, -0.5 * g);
    return tau == kNever ? kNever : t0 + tau;
  }
};

// Static floor at z = 0.
class StaticFloor final : public Drive {
 public:
  double z(double) const override { return 0.0; }
  double vz(double) const override { return 0.0; }
  double z_max() const override { return 0.0; }
  double z_min() const override { return 0.0; }
  FloorHit next_contact(double t0, double z0, double vz0, double g) const override {
    const double tau = entering_root(z0 - 0.5, vz0, -0.5 * g);
    return {tau == kNever ? kNever : t0 + tau, false};
  }
  bool search_walks() const override { return false; }
};

// Two parabolas per period T = 2 pi / omega: on half period k (t in [k T/2, (k+1) T/2]),
// z_f = sigma_k 4 A s (1 - s), s = 2 (t - k T/2) / T, sigma_k = +1 for even k, -1 for odd.
// Same zeros, extrema and period as A sin(omega t); position and velocity continuous;
// peak velocity 8A/T = (4/pi) A omega, acceleration +-32 A/T^2 = (8/pi^2) A omega^2.
class BiParabolicDrive final : public Drive {
 public:
  BiParabolicDrive(double amplitude, double omega)
      : A_(amplitude), half_(std::numbers::pi / omega), v0_(4.0 * amplitude / half_),
        acc_(4.0 * amplitude / (half_ * half_)) {}
  double z(double t) const override;
  double vz(double t) const override;
  double z_max() const override { return A_; }
  double z_min() const override { return -A_; }
  FloorHit next_contact(double t0, double z0, double vz0, double g) const override;
  double half_period() const { return half_; }

 private:
  double A_, half_;  // amplitude, T/2
  double v0_;        // |velocity| at the zeros: 8A/T = 4A/(T/2)
  double acc_;       // |z_f''| / 2 = 16 A / T^2 = 4A/(T/2)^2
};

// z_f = A sin(omega t). Contacts by conservative advancement: with |h''| <= g + A omega^2
// for the gap h = z - 1/2 - z_f, h(t + tau) >= h + h' tau - M tau^2 / 2, so stepping to the
// root of that lower bound never passes the first contact.
class SineDrive final : public Drive {
 public:
  SineDrive(double amplitude, double omega) : A_(amplitude), w_(omega) {}
  double z(double t) const override { return A_ * std::sin(w_ * t); }
  double vz(double t) const override { return A_ * w_ * std::cos(w_ * t); }
  double z_max() const override { return A_; }
  double z_min() const override { return -A_; }
  FloorHit next_contact(double t0, double z0, double vz0, double g) const override;

 private:
  double A_, w_;
};

std::unique_ptr<Drive> make_drive(const DriveParams& p);

}  // namespace lf::granular
