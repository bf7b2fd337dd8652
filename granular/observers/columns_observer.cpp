#include "granular/observers/columns_observer.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "granular/observers/h5_vectors.hpp"

namespace lf::granular {

ColumnsObserver::Config ColumnsObserver::Config::from_scene(const Scene& s) {
  Config c;
  c.column_dt = s.real("observe.column_dt");
  c.column_dx = s.real("observe.column_dx");
  c.transient = s.real("observe.transient");
  c.mean_store = mean_store_from_scene(s);
  return c;
}

void ColumnsObserver::on_start(const RunInfo& info, const Sample& /*s*/) {
  if (started_) return;  // restored
  nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(info.box.lx / cfg_.column_dx - 1e-9)));
  dx_ = info.box.lx / static_cast<double>(nx_);
  cnt_.assign(nx_, 0.0);
  svz_.assign(nx_, 0.0);
  started_ = true;
}

void ColumnsObserver::on_sample(const Sample& s) {
  if (!started_ || s.t < cfg_.transient) return;
  std::fill(cnt_.begin(), cnt_.end(), 0.0);
  std::fill(svz_.begin(), svz_.end(), 0.0);
  const auto last = static_cast<std::ptrdiff_t>(nx_) - 1;
  for (std::size_t k = 0; k < s.n; ++k) {
    const auto j = static_cast<std::size_t>(
        std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(std::floor(s.x[k] / dx_)), 0, last));
    cnt_[j] += 1;
    svz_[j] += s.vz[k];
  }
  t_.push_back(s.t);
  for (std::size_t j = 0; j < nx_; ++j) {
    n_.push_back(cnt_[j]);
    vz_.push_back(cnt_[j] > 0 ? svz_[j] / cnt_[j] : 0.0);
  }
}

void ColumnsObserver::write(H5Writer& out, const std::string& g) const {
  if (!started_) return;
  std::vector<double> x(nx_);
  for (std::size_t j = 0; j < nx_; ++j) x[j] = (static_cast<double>(j) + 0.5) * dx_;
  out.group(g);
  out.append_scale(g + "/t", t_, "sqrt(d/g)", "sample time");
  out.scale(g + "/x", x, "d", "column centre x_j = (j + 1/2) dx");
  out.append(g + "/n", n_, {"t", "x"}, "1", "number of particles in the column", H5Store::I64);
  out.append(g + "/vz", vz_, {"t", "x"}, "sqrt(g d)",
             "mean vertical velocity of the particles in the column (0: empty)", cfg_.mean_store);
  out.attr(g, "column_dt", cfg_.column_dt);
  out.attr(g, "column_dx", dx_);
  out.attr(g, "transient", cfg_.transient);
}

void ColumnsObserver::flush(H5Writer& out, const std::string& g) {
  write(out, g);
  t_.clear();
  n_.clear();
  vz_.clear();
}

void ColumnsObserver::save(H5Writer& out, const std::string& g) const {
  using namespace obs_io;
  out.group(g);
  put(out, g, "geometry", std::vector<double>{static_cast<double>(nx_), dx_, started_ ? 1.0 : 0.0});
  put(out, g, "t", t_);
  put(out, g, "n", n_);
  put(out, g, "vz", vz_);
}

void ColumnsObserver::restore(const H5Reader& in, const std::string& g) {
  using namespace obs_io;
  const auto geo = get(in, g, "geometry");
  if (geo.size() != 3) throw InputError("columns observer: bad checkpoint in " + in.path().string());
  if (geo[2] == 0.0) return;
  nx_ = static_cast<std::size_t>(geo[0]);
  dx_ = geo[1];
  t_ = get(in, g, "t");
  n_ = get(in, g, "n");
  vz_ = get(in, g, "vz");
  cnt_.assign(nx_, 0.0);
  svz_.assign(nx_, 0.0);
  started_ = true;
}

}  // namespace lf::granular
