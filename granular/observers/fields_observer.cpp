#include "granular/observers/fields_observer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"

namespace lf::granular {

FieldsObserver::Config FieldsObserver::Config::from_scene(const Scene& s) {
  Config c;
  c.sample_dt = s.real("observe.sample_dt");
  c.bin = s.real("observe.field_bin");
  c.zmax = s.real("observe.field_zmax");
  c.window_periods = static_cast<int>(s.integer("observe.window_periods"));
  c.window_bin = s.real("observe.window_bin");
  c.block_dt = s.real("observe.block_dt");
  c.transient = s.real("observe.transient");
  c.mean_store = mean_store_from_scene(s);
  return c;
}

namespace {
// x bins fit the box exactly (edge lx / nx ~ bin); z bins have edge `bin` from the floor.
FieldsObserver::Grid make_grid(double lx, double zmax, double bin) {
  FieldsObserver::Grid g;
  g.nx = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(lx / bin - 1e-9)));
  g.dx = lx / static_cast<double>(g.nx);
  g.nz = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(zmax / bin - 1e-9)));
  g.dz = bin;
  return g;
}
// Bin of a sphere, or npos above the grid. z is the height above the floor.
inline std::size_t bin_of(const FieldsObserver::Grid& g, double x, double z) {
  if (!(z >= 0)) z = 0;  // round-off at the floor
  const auto iz = static_cast<std::size_t>(z / g.dz);
  if (iz >= g.nz) return static_cast<std::size_t>(-1);
  auto ix = static_cast<std::ptrdiff_t>(std::floor(x / g.dx));
  ix = std::clamp<std::ptrdiff_t>(ix, 0, static_cast<std::ptrdiff_t>(g.nx) - 1);
  return iz * g.nx + static_cast<std::size_t>(ix);
}
std::vector<double> centres(std::size_t n, double d) {
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = (static_cast<double>(i) + 0.5) * d;
  return c;
}
}  // namespace

void FieldsObserver::on_start(const RunInfo& info, const Sample& /*s*/) {
  if (started_) return;  // restored from a checkpoint: keep the accumulators
  const double lx = info.box.lx;
  ly_ = info.box.ly;
  const double F = static_cast<double>(info.n_particles) / (lx * ly_);
  const double zmax = cfg_.zmax > 0 ? cfg_.zmax : 4.0 * F + 20.0;
  grid_ = make_grid(lx, zmax, cfg_.bin);
  wgrid_ = make_grid(lx, zmax, cfg_.window_bin);
  // W drive periods; without a drive, W time units.
  const double period = info.drive.omega > 0 && info.drive.kind != DriveKind::None
                            ? 2.0 * std::numbers::pi / info.drive.omega
                            : 1.0;
  window_len_ = cfg_.window_periods * period;
  bins_.assign(grid_.size(), Bin{});
  wbins_.assign(wgrid_.size(), WindowBin{});
  started_ = true;
}

void FieldsObserver::on_sample(const Sample& s) {
  if (!started_ || s.t < cfg_.transient) return;
  const auto w = static_cast<std::int64_t>(std::floor((s.t - cfg_.transient) / window_len_));
  if (w != cur_win_) {
    if (cur_win_ >= 0) flush_window();
    cur_win_ = w;
  }
  const auto b = static_cast<std::int64_t>(std::floor((s.t - cfg_.transient) / cfg_.block_dt));
  if (b != cur_blk_) {
    if (cur_blk_ >= 0) flush_block();
    cur_blk_ = b;
  }
  constexpr auto none = static_cast<std::size_t>(-1);
  for (std::size_t k = 0; k < s.n; ++k) {
    const double zr = s.z[k] - s.floor_z;
    const std::size_t i = bin_of(grid_, s.x[k], zr);
    if (i == none) {
      overflow_ += 1;
      continue;
    }
    const double vx = s.vx[k], vy = s.vy[k], vz = s.vz[k];
    Bin& b = bins_[i];
    b.cnt += 1;
    b.svx += vx;
    b.svy += vy;
    b.svz += vz;
    b.sv2 += vx * vx + vy * vy + vz * vz;
    b.bcnt += 1;
    b.bsvz += vz;
    const std::size_t j = bin_of(wgrid_, s.x[k], zr);
    if (j != none) {
      WindowBin& w = wbins_[j];
      w.cnt += 1;
      w.svx += vx;
      w.svz += vz;
    }
  }
  ++samples_;
  ++cur_win_samples_;
  ++cur_blk_samples_;
}

void FieldsObserver::flush_window() {
  // A window's fields: mean particles per bin and per sample, and mean velocities
  // (0 in an empty bin; window_count says how many particle-samples each mean holds).
  const double ns = static_cast<double>(std::max<std::size_t>(cur_win_samples_, 1));
  win_t_.push_back(cfg_.transient + (static_cast<double>(cur_win_) + 0.5) * window_len_);
  win_samples_.push_back(static_cast<double>(cur_win_samples_));
  for (const WindowBin& w : wbins_) {
    const double c = w.cnt;
    win_cnt_.push_back(c);
    win_n_.push_back(c / ns);
    win_vx_.push_back(c > 0 ? w.svx / c : 0.0);
    win_vz_.push_back(c > 0 ? w.svz / c : 0.0);
  }
  std::fill(wbins_.begin(), wbins_.end(), WindowBin{});
  cur_win_samples_ = 0;
}

void FieldsObserver::flush_block() {
  blk_t_.push_back(cfg_.transient + (static_cast<double>(cur_blk_) + 0.5) * cfg_.block_dt);
  blk_samples_.push_back(static_cast<double>(cur_blk_samples_));
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    blk_cnt_.push_back(bins_[i].bcnt);
    blk_vz_.push_back(bins_[i].bcnt > 0 ? bins_[i].bsvz / bins_[i].bcnt : 0.0);
  }
  for (Bin& b : bins_) b.bcnt = b.bsvz = 0;
  cur_blk_samples_ = 0;
}

namespace {
template <class B>
std::vector<double> column(const std::vector<B>& bins, double B::*sum) {
  std::vector<double> c(bins.size());
  for (std::size_t i = 0; i < bins.size(); ++i) c[i] = bins[i].*sum;
  return c;
}
template <class B>
void set_column(std::vector<B>& bins, double B::*sum, const std::vector<double>& c, const H5Reader& in,
                const std::string& name) {
  if (c.size() != bins.size())
    throw InputError(fmt::format("fields observer: '{}': {} holds {} bins, the grid {}", in.path().string(), name,
                                 c.size(), bins.size()));
  for (std::size_t i = 0; i < c.size(); ++i) bins[i].*sum = c[i];
}
}  // namespace

std::vector<double> FieldsObserver::counts() const { return column(bins_, &Bin::cnt); }

std::vector<double> FieldsObserver::density() const {
  std::vector<double> n(grid_.size(), 0.0);
  const double vol = grid_.dx * grid_.dz * ly_;
  if (samples_ == 0) return n;
  for (std::size_t i = 0; i < n.size(); ++i) n[i] = bins_[i].cnt / (static_cast<double>(samples_) * vol);
  return n;
}
std::vector<double> FieldsObserver::mean_vx() const {
  std::vector<double> v(grid_.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = bins_[i].cnt > 0 ? bins_[i].svx / bins_[i].cnt : 0.0;
  return v;
}
std::vector<double> FieldsObserver::mean_vz() const {
  std::vector<double> v(grid_.size(), 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = bins_[i].cnt > 0 ? bins_[i].svz / bins_[i].cnt : 0.0;
  return v;
}
std::vector<double> FieldsObserver::temperature() const {
  // 3T = <v^2> - <v>^2 (Sec. sec:Description), per bin over all particle-samples.
  std::vector<double> T(grid_.size(), 0.0);
  for (std::size_t i = 0; i < T.size(); ++i) {
    const Bin& b = bins_[i];
    const double c = b.cnt;
    if (c < 2) continue;
    const double mx = b.svx / c, my = b.svy / c, mz = b.svz / c;
    T[i] = std::max(0.0, (b.sv2 / c - (mx * mx + my * my + mz * mz)) / 3.0);
  }
  return T;
}

void FieldsObserver::write(H5Writer& out, const std::string& g) const {
  if (!started_) return;
  out.group(g);
  out.scale(g + "/x", centres(grid_.nx, grid_.dx), "d", "bin centre along x");
  out.scale(g + "/z", centres(grid_.nz, grid_.dz), "d", "bin centre: height above the floor");
  out.dataset(g + "/n", density(), {"z", "x"}, "1/d^3", "time-averaged number density");
  out.dataset(g + "/vx", mean_vx(), {"z", "x"}, "sqrt(g d)", "time-averaged v_x");
  out.dataset(g + "/vz", mean_vz(), {"z", "x"}, "sqrt(g d)", "time-averaged v_z");
  out.dataset(g + "/T", temperature(), {"z", "x"}, "m g d",
              "granular temperature, 3T = <v^2> - <v>^2 per bin");
  out.dataset(g + "/count", counts(), {"z", "x"}, "1", "particle-samples accumulated per bin", H5Store::I64);
  out.attr(g, "samples", static_cast<std::int64_t>(samples_));
  out.attr(g, "sample_dt", cfg_.sample_dt);
  out.attr(g, "transient", cfg_.transient);
  out.attr(g, "bin_x", grid_.dx);
  out.attr(g, "bin_z", grid_.dz);
  out.attr(g, "ly", ly_);
  out.attr(g, "overflow", overflow_);
  // short-time windows (appended)
  const H5Store ms = cfg_.mean_store;
  out.append_scale(g + "/window_t", win_t_, "sqrt(d/g)", "centre time of the window");
  out.scale(g + "/wx", centres(wgrid_.nx, wgrid_.dx), "d", "window-grid bin centre along x");
  out.scale(g + "/wz", centres(wgrid_.nz, wgrid_.dz), "d", "window-grid bin centre above the floor");
  out.append(g + "/window_samples", win_samples_, {"window_t"}, "1", "samples in the window", H5Store::I64);
  const std::vector<std::string> wd{"window_t", "wz", "wx"};
  out.append(g + "/window_n", win_n_, wd, "1", "mean particles per bin in the window", ms);
  out.append(g + "/window_vx", win_vx_, wd, "sqrt(g d)", "window-averaged v_x (0: empty bin)", ms);
  out.append(g + "/window_vz", win_vz_, wd, "sqrt(g d)", "window-averaged v_z (0: empty bin)", ms);
  out.append(g + "/window_count", win_cnt_, wd, "1", "particle-samples in the bin and window", H5Store::I64);
  out.attr(g, "window_duration", window_len_);
  out.attr(g, "window_periods", static_cast<std::int64_t>(cfg_.window_periods));
  // blocks (appended)
  out.append_scale(g + "/block_t", blk_t_, "sqrt(d/g)", "centre time of the block");
  out.append(g + "/block_samples", blk_samples_, {"block_t"}, "1", "samples in the block", H5Store::I64);
  out.append(g + "/block_vz", blk_vz_, {"block_t", "z", "x"}, "sqrt(g d)", "block-averaged v_z");
  out.append(g + "/block_count", blk_cnt_, {"block_t", "z", "x"}, "1",
             "particle-samples in the bin and block", H5Store::I64);
  out.attr(g, "block_dt", cfg_.block_dt);
}

void FieldsObserver::flush(H5Writer& out, const std::string& g) {
  write(out, g);
  windows_flushed_ += win_samples_.size();
  for (auto* v : {&win_t_, &win_samples_, &win_n_, &win_vx_, &win_vz_, &win_cnt_, &blk_t_, &blk_samples_,
                  &blk_vz_, &blk_cnt_})
    v->clear();
}

void FieldsObserver::save(H5Writer& out, const std::string& g) const {
  using namespace obs_io;
  out.group(g);
  put(out, g, "geometry",
      std::vector<double>{static_cast<double>(grid_.nx), static_cast<double>(grid_.nz), grid_.dx,
                          grid_.dz, static_cast<double>(wgrid_.nx), static_cast<double>(wgrid_.nz),
                          wgrid_.dx, wgrid_.dz, ly_, window_len_, started_ ? 1.0 : 0.0});
  put(out, g, "counters",
      std::vector<double>{static_cast<double>(samples_), overflow_, static_cast<double>(cur_win_),
                          static_cast<double>(cur_win_samples_), static_cast<double>(cur_blk_),
                          static_cast<double>(cur_blk_samples_), static_cast<double>(windows_flushed_)});
  // each sum as its own dataset, as before the sums of a bin were kept together
  put(out, g, "cnt", column(bins_, &Bin::cnt));
  put(out, g, "svx", column(bins_, &Bin::svx));
  put(out, g, "svy", column(bins_, &Bin::svy));
  put(out, g, "svz", column(bins_, &Bin::svz));
  put(out, g, "sv2", column(bins_, &Bin::sv2));
  put(out, g, "wcnt", column(wbins_, &WindowBin::cnt));
  put(out, g, "wsvx", column(wbins_, &WindowBin::svx));
  put(out, g, "wsvz", column(wbins_, &WindowBin::svz));
  put(out, g, "win_t", win_t_);
  put(out, g, "win_samples", win_samples_);
  put(out, g, "win_n", win_n_);
  put(out, g, "win_vx", win_vx_);
  put(out, g, "win_vz", win_vz_);
  put(out, g, "win_cnt", win_cnt_);
  put(out, g, "bcnt", column(bins_, &Bin::bcnt));
  put(out, g, "bsvz", column(bins_, &Bin::bsvz));
  put(out, g, "blk_t", blk_t_);
  put(out, g, "blk_samples", blk_samples_);
  put(out, g, "blk_vz", blk_vz_);
  put(out, g, "blk_cnt", blk_cnt_);
}

void FieldsObserver::restore(const H5Reader& in, const std::string& g) {
  using namespace obs_io;
  const auto geo = get(in, g, "geometry");
  if (geo.size() != 11) throw InputError("fields observer: bad checkpoint in " + in.path().string());
  if (geo[10] == 0.0) return;  // saved before on_start: nothing to restore
  grid_ = {static_cast<std::size_t>(geo[0]), static_cast<std::size_t>(geo[1]), geo[2], geo[3]};
  wgrid_ = {static_cast<std::size_t>(geo[4]), static_cast<std::size_t>(geo[5]), geo[6], geo[7]};
  ly_ = geo[8];
  window_len_ = geo[9];
  const auto c = get(in, g, "counters");
  if (c.size() < 6) throw InputError("fields observer: bad checkpoint in " + in.path().string());
  samples_ = static_cast<std::size_t>(c[0]);
  overflow_ = c[1];
  cur_win_ = static_cast<std::int64_t>(c[2]);
  cur_win_samples_ = static_cast<std::size_t>(c[3]);
  cur_blk_ = static_cast<std::int64_t>(c[4]);
  cur_blk_samples_ = static_cast<std::size_t>(c[5]);
  windows_flushed_ = c.size() > 6 ? static_cast<std::size_t>(c[6]) : 0;
  // the grids' sizes come from the file: the stored sums must match them before anything is
  // allocated for them (a damaged geometry must not ask for an impossible grid)
  if (get(in, g, "cnt").size() != grid_.size() || get(in, g, "wcnt").size() != wgrid_.size())
    throw InputError(fmt::format("fields observer: '{}': the stored sums do not match the stored grid ({} x {}, "
                                 "window grid {} x {})",
                                 in.path().string(), grid_.nx, grid_.nz, wgrid_.nx, wgrid_.nz));
  bins_.assign(grid_.size(), Bin{});
  wbins_.assign(wgrid_.size(), WindowBin{});
  for (auto [name, m] : {std::pair{"cnt", &Bin::cnt}, {"svx", &Bin::svx}, {"svy", &Bin::svy}, {"svz", &Bin::svz},
                         {"sv2", &Bin::sv2}, {"bcnt", &Bin::bcnt}, {"bsvz", &Bin::bsvz}})
    set_column(bins_, m, get(in, g, name), in, g + "/" + name);
  for (auto [name, m] : {std::pair{"wcnt", &WindowBin::cnt}, {"wsvx", &WindowBin::svx}, {"wsvz", &WindowBin::svz}})
    set_column(wbins_, m, get(in, g, name), in, g + "/" + name);
  win_t_ = get(in, g, "win_t");
  win_samples_ = get(in, g, "win_samples");
  win_n_ = get(in, g, "win_n");
  win_vx_ = get(in, g, "win_vx");
  win_vz_ = get(in, g, "win_vz");
  win_cnt_ = get(in, g, "win_cnt");
  blk_t_ = get(in, g, "blk_t");
  blk_samples_ = get(in, g, "blk_samples");
  blk_vz_ = get(in, g, "blk_vz");
  blk_cnt_ = get(in, g, "blk_cnt");
  started_ = true;
}

}  // namespace lf::granular
