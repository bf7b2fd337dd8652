#include "granular/drive.hpp"

#include <cmath>

namespace lf::granular {

namespace {
constexpr int kMaxSegments = 64;      // half periods searched before a recheck
constexpr int kMaxSineSteps = 400;    // advancement steps before a recheck
constexpr double kSineContact = 1e-13;  // gap (in d) treated as touching, sine drive
}  // namespace

double BiParabolicDrive::z(double t) const {
  const double k = std::floor(t / half_);
  const double u = t - k * half_;
  const double sigma = (static_cast<long long>(k) % 2 == 0) ? 1.0 : -1.0;
  return sigma * u * (v0_ - acc_ * u);
}

double BiParabolicDrive::vz(double t) const {
  const double k = std::floor(t / half_);
  const double u = t - k * half_;
  const double sigma = (static_cast<long long>(k) % 2 == 0) ? 1.0 : -1.0;
  return sigma * (v0_ - 2.0 * acc_ * u);
}

FloorHit BiParabolicDrive::next_contact(double t0, double z0, double vz0, double g) const {
  double ts = band_entry(t0, z0, vz0, g, A_);
  if (ts == kNever) return {};
  double k = std::floor(ts / half_);
  for (int seg = 0; seg < kMaxSegments; ++seg, k += 1.0) {
    const double tk = k * half_;
    const double tend = tk + half_;
    if (ts < tk) ts = tk;  // (rounding of floor())
    const double sigma = (static_cast<long long>(k) % 2 == 0) ? 1.0 : -1.0;
    const double u = ts - tk;
    // sphere and floor at ts, from the sphere's state at t0 (no accumulated drift)
    const double d = ts - t0;
    const double zs = z0 + d * (vz0 - 0.5 * g * d);
    const double vs = vz0 - g * d;
    const double zf = sigma * u * (v0_ - acc_ * u);
    const double uf = sigma * (v0_ - 2.0 * acc_ * u);
    // gap h(tau) = c + b tau + a tau^2 on this half period
    const double c = zs - 0.5 - zf;
    const double b = vs - uf;
    const double a = sigma * acc_ - 0.5 * g;
    const double tau = entering_root(c, b, a);
    if (tau != kNever && ts + tau <= tend) return {ts + tau, false};
    ts = tend;
  }
  return {ts, true};
}

FloorHit SineDrive::next_contact(double t0, double z0, double vz0, double g) const {
  double t = band_entry(t0, z0, vz0, g, A_);
  if (t == kNever) return {};
  const double M = g + A_ * w_ * w_;
  for (int step = 0; step < kMaxSineSteps; ++step) {
    const double d = t - t0;
    const double h = z0 + d * (vz0 - 0.5 * g * d) - 0.5 - A_ * std::sin(w_ * t);
    const double hp = vz0 - g * d - A_ * w_ * std::cos(w_ * t);
    if (h <= kSineContact && hp < 0.0) return {t, false};
    double tau;  // root of the lower bound h + hp tau - M tau^2 / 2
    const double hh = h > 0.0 ? h : 0.0;
    const double s = std::sqrt(hp * hp + 2.0 * M * hh);
    if (hp < 0.0)
      tau = 2.0 * hh / (s - hp);
    else
      tau = (hp + s) / M;
    // grazing (h ~ 0, h' >= 0: moving away): step at least a little to make progress;
    // while approaching (h' < 0) the step is never enlarged, so no contact is skipped
    const double min_step = 1e-9 / (1.0 + w_);
    if (hp >= 0.0 && tau < min_step) tau = min_step;
    t += tau;
  }
  return {t, true};
}

std::unique_ptr<Drive> make_drive(const DriveParams& p) {
  switch (p.kind) {
    case DriveKind::BiParabolic:
      if (p.amplitude > 0.0 && p.omega > 0.0)
        return std::make_unique<BiParabolicDrive>(p.amplitude, p.omega);
      break;
    case DriveKind::Sine:
      if (p.amplitude > 0.0 && p.omega > 0.0) return std::make_unique<SineDrive>(p.amplitude, p.omega);
      break;
    case DriveKind::None:
      break;
  }
  return std::make_unique<StaticFloor>();
}

}  // namespace lf::granular
