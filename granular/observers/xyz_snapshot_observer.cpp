#include "granular/observers/xyz_snapshot_observer.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"

namespace lf::granular {

XyzSnapshotObserver::~XyzSnapshotObserver() {
  if (f_) std::fclose(f_);
}

void XyzSnapshotObserver::on_start(const RunInfo& info, const Sample& s) {
  x_periodic_ = info.box.x_boundary == XBoundary::Periodic;
  y_periodic_ = info.box.y_periodic;
  namespace fs = std::filesystem;
  const fs::path p(file_);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  if (restored_) {
    // Drop frames written after the checkpoint (they will be written again).
    std::error_code ec;
    if (fs::exists(p) && static_cast<std::int64_t>(fs::file_size(p)) > bytes_)
      fs::resize_file(p, static_cast<std::uintmax_t>(bytes_), ec);
    f_ = std::fopen(file_.c_str(), "ab");
  } else {
    f_ = std::fopen(file_.c_str(), "wb");
  }
  if (!f_) throw RunError(fmt::format("cannot write snapshots to '{}'", file_));
  if (!restored_) frame(s);
}

void XyzSnapshotObserver::on_sample(const Sample& s) { frame(s); }

void XyzSnapshotObserver::on_finish(const Sample& /*s*/) {
  if (f_) std::fflush(f_);
}

void XyzSnapshotObserver::frame(const Sample& s) {
  if (!f_ || !s.box) return;
  double top = 1.0;
  for (std::size_t k = 0; k < s.n; ++k) top = std::max(top, s.z[k] - s.floor_z + 1.0);
  const double lz = s.box->z_periodic ? s.box->lz : top;
  const double oz = s.box->z_periodic ? 0.0 : s.floor_z;
  fmt::print(f_, "{}\n", s.n);
  fmt::print(f_,
             "Lattice=\"{:.10g} 0 0 0 {:.10g} 0 0 0 {:.10g}\" Origin=\"0 0 {:.10g}\" "
             "Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 Time={:.10g} pbc=\"{} {} {}\"\n",
             s.box->lx, s.box->ly, lz, oz, s.t, x_periodic_ ? 'T' : 'F', y_periodic_ ? 'T' : 'F',
             s.box->z_periodic ? 'T' : 'F');
  for (std::size_t k = 0; k < s.n; ++k)
    fmt::print(f_, "S {:.8g} {:.8g} {:.8g} {:.8g} {:.8g} {:.8g} 0.5\n", s.x[k], s.y[k], s.z[k], s.vx[k],
               s.vy[k], s.vz[k]);
  std::fflush(f_);
  bytes_ = static_cast<std::int64_t>(std::ftell(f_));
  ++frames_;
}

void XyzSnapshotObserver::write(H5Writer& out, const std::string& g) const {
  out.group(g);
  out.attr(g, "file", file_);
  out.attr(g, "frames", frames_);
  out.attr(g, "every", every_);
}

void XyzSnapshotObserver::save(H5Writer& out, const std::string& g) const {
  out.group(g);
  obs_io::put(out, g, "state", std::vector<double>{static_cast<double>(frames_), static_cast<double>(bytes_)});
}

void XyzSnapshotObserver::restore(const H5Reader& in, const std::string& g) {
  const auto st = obs_io::get(in, g, "state");
  if (st.size() != 2) throw InputError("xyz observer: bad checkpoint in " + in.path().string());
  frames_ = static_cast<std::int64_t>(st[0]);
  bytes_ = static_cast<std::int64_t>(st[1]);
  restored_ = true;
}

}  // namespace lf::granular
