#include "granular/cells.hpp"

#include <cmath>
#include <limits>

namespace lf::granular {

void CellGrid::setup(std::size_t n_spheres) {
  head.assign(static_cast<std::size_t>(n[0]) * n[1] * n[2], Head{});
  more.assign(head.size(), 0);
  next_buf.assign(n_spheres + 1, -1);
  prev.assign(n_spheres, -1);
  for (int d = 0; d < 3; ++d) {
    faces[d].resize(2 * static_cast<std::size_t>(n[d]));
    for (int i = 0; i < n[d]; ++i) faces[d][2 * i] = face_lo(d, i), faces[d][2 * i + 1] = face_hi(d, i);
    around[d].assign(n[d], Around{});
    for (int i = 0; i < n[d]; ++i) {
      Around& a = around[d][i];
      for (int o = -1; o <= 1; ++o) {
        int k = i + o;
        if (k < 0 || k >= n[d]) {
          if (!periodic[d]) continue;
          k = (k + n[d]) % n[d];
        }
        a.c[a.n++] = k;
        if (a.runs > 0 && a.run_start[a.runs - 1] + a.run_len[a.runs - 1] == k) {
          ++a.run_len[a.runs - 1];
        } else {
          a.run_start[a.runs] = k;
          a.run_len[a.runs++] = 1;
        }
      }
    }
  }
}

int CellGrid::coord(int d, double pos) const {
  int i = static_cast<int>(std::floor((pos - lo[d]) / size[d]));
  if (i < 0) i = periodic[d] ? n[d] - 1 : 0;
  if (i >= n[d]) i = periodic[d] ? 0 : n[d] - 1;
  return i;
}

void CellGrid::insert(std::int32_t k, int id) {
  const std::int32_t h = head[id].first;
  std::int32_t* next = this->next();
  next[k] = h;
  prev[k] = -1;
  if (h >= 0) prev[h] = k;
  more[id] = head[id].second >= 0;
  head[id] = Head{k, h};
}

void CellGrid::remove(std::int32_t k, int id) {
  std::int32_t* next = this->next();
  const std::int32_t p = prev[k], nx = next[k];
  if (p >= 0)
    next[p] = nx;
  else
    head[id].first = nx;
  if (nx >= 0) prev[nx] = p;
  next[k] = prev[k] = -1;
  // next()[-1] == -1: an empty or one-member cell gets -1 without a branch
  const std::int32_t f = head[id].first;
  head[id].second = next[f];
  more[id] = next[head[id].second] >= 0;
}

std::size_t CellGrid::memory_bytes() const {
  return head.size() * (sizeof(Head) + sizeof(std::uint8_t)) +
         (faces[0].size() + faces[1].size() + faces[2].size()) * sizeof(double) +
         (around[0].size() + around[1].size() + around[2].size()) * sizeof(Around) +
         (next_buf.size() + prev.size()) * sizeof(std::int32_t);
}

}  // namespace lf::granular
