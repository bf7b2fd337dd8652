#pragma once
// Coarse-grained fields on bins in (x, z), averaged over y (the paper's Fig. fig:2dfields):
// number density n, velocity (v_x, v_z) and granular temperature T with
// 3T = <v^2> - <v>^2 per bin (Sec. sec:Description; m = 1).
//
//  * time-averaged over the run (accumulated sums, never stored per sample) on bins of
//    edge observe.field_bin, z measured from the floor (box frame) up to observe.field_zmax;
//  * short-time averages over windows of observe.window_periods drive periods, on the
//    coarser grid observe.window_bin, stored as a time series (velocity correlation F_v);
//  * the v_z field averaged over blocks of observe.block_dt (errors of C by blocks).
// Samples before observe.transient are ignored. HDF5 layout: see docs/observables.md.
// Windows and blocks are appended to the run file at each flush() and then dropped from
// memory (windows() counts all of them); the time-averaged fields are overwritten.
#include <cstdint>
#include <string>
#include <vector>

#include "common/h5.hpp"
#include "common/scene.hpp"
#include "granular/observer.hpp"

namespace lf::granular {

class FieldsObserver : public Observer {
 public:
  struct Config {
    double sample_dt = 0.02;
    double bin = 1.0;
    double zmax = 0.0;  // 0: automatic, 4 F + 20 with F = N / (lx ly)
    int window_periods = 5;
    double window_bin = 2.0;
    double block_dt = 50.0;
    double transient = 10.0;
    // storage of the window means (observe.mean_precision; float64 keeps unit checks exact)
    H5Store mean_store = H5Store::F64;
    static Config from_scene(const Scene& scene);
  };
  explicit FieldsObserver(Config c) : cfg_(c) {}

  std::string name() const override { return "fields"; }
  double sample_interval() const override { return cfg_.sample_dt; }
  void on_start(const RunInfo& info, const Sample& s) override;
  void on_sample(const Sample& s) override;
  void write(H5Writer& out, const std::string& group) const override;
  void flush(H5Writer& out, const std::string& group) override;
  void save(H5Writer& out, const std::string& group) const override;
  void restore(const H5Reader& in, const std::string& group) override;

  // Geometry (valid after on_start).
  struct Grid {
    std::size_t nx = 0, nz = 0;
    double dx = 1, dz = 1;
    std::size_t size() const { return nx * nz; }
  };
  const Grid& grid() const { return grid_; }
  const Grid& window_grid() const { return wgrid_; }
  std::size_t samples() const { return samples_; }
  std::size_t windows() const { return windows_flushed_ + win_samples_.size(); }
  double window_duration() const { return window_len_; }
  // Time-averaged fields, row-major [z][x] (what write() stores).
  std::vector<double> density() const;
  std::vector<double> mean_vx() const;
  std::vector<double> mean_vz() const;
  std::vector<double> temperature() const;
  std::vector<double> counts() const;

 private:
  void flush_window();
  void flush_block();

  Config cfg_;
  Grid grid_, wgrid_;
  double ly_ = 1, window_len_ = 1;
  bool started_ = false;
  // The sums of one bin side by side: a sample adds each sphere to one bin of each grid, and
  // with one array per sum that touched seven cache lines per sphere, one per sum (the
  // narrow box's 3400 bins x 7 sums x 8 B outgrow the L2 cache and evicted the engine's
  // data). One line per bin: whole-run sums (cnt, svx, svy, svz, sv2), the block's (bcnt, bsvz).
  struct alignas(64) Bin {
    double cnt = 0, svx = 0, svy = 0, svz = 0, sv2 = 0, bcnt = 0, bsvz = 0;
  };
  struct alignas(32) WindowBin {
    double cnt = 0, svx = 0, svz = 0;
  };
  std::vector<Bin> bins_;
  std::vector<WindowBin> wbins_;
  std::size_t samples_ = 0;
  double overflow_ = 0;  // particle-samples above zmax
  // current window (index cur_win_) and the stored ones
  std::int64_t cur_win_ = -1;
  std::size_t cur_win_samples_ = 0;
  std::vector<double> win_t_, win_samples_, win_n_, win_vx_, win_vz_, win_cnt_;  // since the last flush
  std::size_t windows_flushed_ = 0;
  // current block and the stored ones
  std::int64_t cur_blk_ = -1;
  std::size_t cur_blk_samples_ = 0;
  std::vector<double> blk_t_, blk_samples_, blk_vz_, blk_cnt_;
};

}  // namespace lf::granular
