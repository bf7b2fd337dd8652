#pragma once
// Cell grid with cell-crossing events. Cells have edges >= 1 d, so every possible partner
// of a sphere is in its own or one of the 26 neighbouring cells. Along z the bottom row
// extends down to -infinity and, for the open-top box, the top row of each column extends
// up to +infinity: the overflow region for high flyers (they keep their column, so the
// neighbour search stays local). Membership is logical: a sphere's cell changes only at
// its cell-crossing events, never by re-binning a rounded position. Which cell a sphere is
// in is kept by the caller (Sphere::cell), not here: the grid holds the cells' lists.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace lf::granular {

struct CellGrid {
  std::array<int, 3> n{1, 1, 1};          // cells per dimension
  std::array<double, 3> lo{0, 0, 0};      // lower edge of cell 0
  std::array<double, 3> size{1, 1, 1};    // cell edge
  std::array<double, 3> length{1, 1, 1};  // box length (periodic dims)
  std::array<bool, 3> periodic{false, false, false};

  // Per cell: its first two spheres (-1 where fewer), read by the pair scan in one load
  // instead of a chain of dependent ones, and whether it holds a third (then the rest is
  // the list from second's next).
  struct Head {
    std::int32_t first = -1, second = -1;
  };
  std::vector<Head> head;
  std::vector<std::uint8_t> more;
  // per sphere k, at [k + 1]: next sphere in its cell, -1; [0] = -1 so that "the next of
  // none" is none (remove() refreshes a cell's Head without branching on its size)
  std::vector<std::int32_t> next_buf;
  std::vector<std::int32_t> prev;   // per sphere: previous in its cell, -1
  // per dimension and cell coordinate c: face_lo() at [2 c], face_hi() at [2 c + 1]
  // (tabulated by setup(): the face ahead is picked by the velocity's sign, no branch)
  std::array<std::vector<double>, 3> faces;
  // Per dimension and cell coordinate, tabulated by setup(): the coordinates of the cell
  // and its neighbours (wrapped where periodic, dropped beyond a wall), and the same as
  // runs of consecutive coordinates (one, or two where they wrap), which the pair scan
  // loads a row at a time.
  struct Around {
    int n = 0, c[3] = {0, 0, 0};
    int runs = 0, run_start[2] = {0, 0}, run_len[2] = {0, 0};
  };
  std::array<std::vector<Around>, 3> around;

  // Size the per-cell and per-sphere arrays for the geometry above (set it first).
  void setup(std::size_t n_spheres);
  int cell_id(int ix, int iy, int iz) const { return (iz * n[1] + iy) * n[0] + ix; }
  const std::int32_t* next() const { return next_buf.data() + 1; }  // next()[-1] == -1
  std::int32_t* next() { return next_buf.data() + 1; }
  // The coordinates of cell `id` (cell_id's inverse).
  std::array<int, 3> coords(int id) const {
    const int nxy = n[0] * n[1];
    const int iz = id / nxy, rest = id - iz * nxy;
    const int iy = rest / n[0];
    return {rest - iy * n[0], iy, iz};
  }
  // Bin a position (used only to place spheres initially or on restore).
  int coord(int d, double pos) const;
  // Sphere k joins / leaves cell `id` (the caller records which cell it is in).
  void insert(std::int32_t k, int id);
  void remove(std::int32_t k, int id);
  // Lower and upper face of sphere k's cell along d (+-inf for the open ends).
  double face_lo(int d, int i) const {
    if (i == 0 && !periodic[d]) return -std::numeric_limits<double>::infinity();
    return lo[d] + i * size[d];
  }
  double face_hi(int d, int i) const {
    if (i == n[d] - 1)
      return periodic[d] ? lo[d] + length[d] : std::numeric_limits<double>::infinity();
    return lo[d] + (i + 1) * size[d];
  }
  std::size_t memory_bytes() const;
};

}  // namespace lf::granular
