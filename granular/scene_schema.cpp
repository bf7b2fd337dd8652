#include "granular/scene_schema.hpp"

namespace lf::granular {

namespace {

SceneSchema build() {
  SceneSchema s("granular");
  // ---- the box ----
  s.real("box.lx", 50.0, 1.0, 1e5, "d", "box width along x (narrow 50, wide 400)");
  s.real("box.ly", 5.0, 1.0, 1e4, "d", "box depth along y");
  s.real("box.lz", 0.0, 0.0, 1e5, "d",
         "box height along z, only for box.z_boundary = pbc (0: a cube fixed by "
         "particles.packing_fraction or particles.number_density)");
  s.choice("box.x_boundary", "ebc", {"pbc", "ebc", "dbc"},
           "x boundaries: periodic, elastic walls, or dissipative walls (box.wall_restitution)");
  s.choice("box.y_boundary", "ebc", {"ebc", "pbc", "dbc"},
           "y boundaries: elastic walls, periodic, or dissipative walls (box.wall_restitution)");
  s.choice("box.z_boundary", "floor", {"floor", "pbc", "lid"},
           "z: the vibrated floor with an open top, periodic (validation boxes), or the floor "
           "with a lid (box.lid_height)");
  s.real("box.wall_restitution", 0.9, 0.0, 1.0, "1", "restitution r_w of dissipative walls");
  s.real("box.lid_height", 0.0, 0.0, 1e5, "d",
         "box.z_boundary = lid: height of the static top wall above the floor's rest position");
  s.real("box.lid_restitution", 1.0, 0.0, 1.0, "1", "box.z_boundary = lid: restitution of the lid");
  // ---- the spheres ----
  s.real("particles.layers", 12.0, 0.0, 1e4, "1",
         "filling layers F = N / (lx ly); used when particles.n = 0");
  s.integer("particles.n", 0, 0, 100000000, "number of spheres N (0: F lx ly)");
  s.real("particles.packing_fraction", 0.0, 0.0, 0.5, "1",
         "periodic cube only: packing fraction phi = N pi / (6 V) fixing the cube (0: unused)");
  s.real("particles.number_density", 0.0, 0.0, 0.95, "1/d^3",
         "periodic cube only: number density n = N / V fixing the cube (0: unused)");
  s.real("particles.restitution", 0.9, 0.0, 1.0, "1", "normal restitution r_p between spheres");
  s.real("particles.tc", 1e-5, 0.0, 1e3, "sqrt(d/g)",
         "TC model: a collision is elastic when either partner collided less than tc ago");
  s.real("particles.temperature", 1.0, 0.0, 1e6, "m g d",
         "initial granular temperature: each velocity component ~ N(0, T)");
  s.real("particles.lattice_spacing", 1.1, 1.0001, 100.0, "d",
         "spacing of the initial lattice above the floor (periodic boxes fit their own)");
  s.real("particles.jitter", 0.8, 0.0, 1.0, "1",
         "random displacement of each lattice site, as a fraction of the free gap");
  // ---- the floor and the drive ----
  s.real("floor.restitution", -1.0, -1.0, 1.0, "1",
         "restitution of sphere-floor collisions (-1: same as particles.restitution)");
  s.choice("drive.kind", "biparabolic", {"biparabolic", "sine", "none"},
           "floor motion: two parabolas per period, A sin(omega t), or a static floor");
  s.real("drive.amplitude", 0.1, 0.0, 100.0, "d", "drive amplitude A");
  s.real("drive.omega", 33.0, 0.0, 1e4, "sqrt(g/d)", "drive angular frequency omega");
  s.real("gravity.g", 1.0, 0.0, 1e4, "g", "gravitational acceleration along -z (0 for gases)");
  // ---- the cell grid ----
  s.real("cells.size", 1.0, 1.0, 1e4, "d", "smallest cell edge (>= one diameter)");
  s.real("cells.height", 0.0, 0.0, 1e6, "d",
         "height of the cell grid above the floor; higher spheres share the top cell of "
         "their column (0: automatic, 4 F + 20 d or the initial lattice top + 10 d)");
  // ---- the run ----
  s.real("run.duration", 100.0, 0.0, 1e12, "sqrt(d/g)", "end time of the run");
  s.integer("run.seed", 1, 0, 9223372036854775807LL, "seed of the initial state");
  s.real("run.checkpoint_every", 100.0, 0.0, 1e12, "sqrt(d/g)",
         "write a checkpoint into RUN.h5 every this many time units (0: only at the end "
         "and on SIGINT/SIGTERM)");
  s.real("run.energy_dt", 0.1, 1e-6, 1e12, "sqrt(d/g)",
         "sampling interval of the energy series in RUN.h5");
  s.boolean("run.check", false,
            "checking mode: no overlap beyond 1e-9 d, no tunnelling, energy balance closed");
  s.real("run.check_interval", 1.0, 1e-6, 1e12, "sqrt(d/g)",
         "checking mode: interval of the full-state checks");
  s.integer("run.collapse_events", 100000, 100, 1000000000,
            "inelastic collapse: this many consecutive events without time advancing stop the run");
  // ---- observers (granular/observers/; read by them, not by the engine) ----
  s.real("observe.sample_dt", 0.02, 1e-6, 1e12, "sqrt(d/g)",
         "sampling interval of the coarse-grained fields and centre-of-mass series");
  s.real("observe.field_bin", 1.0, 0.01, 1e3, "d", "bin edge of the (x, z) fields");
  s.real("observe.field_zmax", 0.0, 0.0, 1e6, "d", "top of the field grid (0: automatic)");
  s.integer("observe.window_periods", 5, 1, 1000000,
            "short-time field averages over windows of this many drive periods");
  s.real("observe.column_dt", 0.02, 1e-6, 1e12, "sqrt(d/g)",
         "sampling interval of the column series n(x, t), v_z(x, t)");
  s.real("observe.column_dx", 1.0, 0.1, 1e3, "d", "column width of n(x, t), v_z(x, t)");
  s.real("observe.xyz_every", 0.0, 0.0, 1e12, "sqrt(d/g)",
         "interval of extended-XYZ particle snapshots (0: none)");
  // windows, transients and column observers (granular/observers/)
  s.real("observe.transient", 10.0, 0.0, 1e12, "sqrt(d/g)",
         "fields, windows and columns ignore samples before this time (initial settling)");
  s.real("observe.window_bin", 2.0, 0.01, 1e3, "d",
         "bin edge of the short-time window fields (coarser than field_bin keeps RUN.h5 small)");
  s.real("observe.block_dt", 50.0, 1e-3, 1e12, "sqrt(d/g)",
         "length of the blocks of the block-averaged v_z field (errors of C)");
  s.choice("observe.mean_precision", "float32", {"float32", "float64"},
           "storage of the mean velocities and densities of the column and window series "
           "(float32: 7 digits, half the bytes; counts are always integers)");
  s.boolean("observe.fields", true, "attach the coarse-grained (x, z) fields observer");
  s.boolean("observe.columns", true, "attach the column series observer n(x, t), v_z(x, t)");
  s.boolean("observe.com", true, "attach the centre-of-mass / kinetic-energy observer");
  s.string("observe.xyz_file", "snapshots.xyz",
           "extended-XYZ snapshot file (relative paths: to the working directory)");
  return s;
}

}  // namespace

const lf::SceneSchema& granular_schema() {
  static const SceneSchema schema = build();
  return schema;
}

}  // namespace lf::granular
