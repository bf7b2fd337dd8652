#pragma once
// Particle snapshots as extended XYZ (read by OVITO and ParaView), every observe.xyz_every
// time units, appended to observe.xyz_file. Each frame:
//   N
//   Lattice="lx 0 0 0 ly 0 0 0 lz" Origin="0 0 z_f" Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 Time=t pbc="T F F"
//   S x y z vx vy vz 0.5            (N lines)
// lz is the height of the highest sphere above the floor + 1 (the box has an open top).
// A resumed run truncates the file back to the frames its checkpoint knew of, so a
// killed-and-resumed run leaves the same file as an uninterrupted one.
#include <cstdint>
#include <cstdio>
#include <string>

#include "granular/observer.hpp"

namespace lf::granular {

class XyzSnapshotObserver : public Observer {
 public:
  XyzSnapshotObserver(double every, std::string file) : every_(every), file_(std::move(file)) {}
  ~XyzSnapshotObserver() override;

  std::string name() const override { return "xyz"; }
  double sample_interval() const override { return every_; }
  void on_start(const RunInfo& info, const Sample& s) override;
  void on_sample(const Sample& s) override;
  void on_finish(const Sample& s) override;
  void write(H5Writer& out, const std::string& group) const override;
  void save(H5Writer& out, const std::string& group) const override;
  void restore(const H5Reader& in, const std::string& group) override;

  std::int64_t frames() const { return frames_; }

 private:
  void frame(const Sample& s);
  double every_;
  std::string file_;
  std::FILE* f_ = nullptr;
  std::int64_t frames_ = 0;
  std::int64_t bytes_ = 0;  // file size after the last frame
  bool restored_ = false;
  bool x_periodic_ = false, y_periodic_ = false;
};

}  // namespace lf::granular
