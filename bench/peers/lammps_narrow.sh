#!/usr/bin/env bash
# The paper's narrow scene (l_x = 50, l_y = 5, ~3000 spheres, A = 0.1, omega = 33) in
# LAMMPS as granular Hookean DEM (k_n = 1e6, restitution 0.9, frictionless, time step a
# fiftieth of the contact time) beside our event-driven engine; prints wall seconds per
# simulated time unit of each and their ratio.
# usage: bash bench/peers/lammps_narrow.sh PATH/TO/leidenfrost [LAMMPS_STEPS]
# needs Debian's lammps (scripts/install-deps.sh --with-peers). One core each (OMP off).
set -euo pipefail
LF=${1:?path to leidenfrost}
STEPS=${2:-22500}
SRC=$(cd "$(dirname "$0")/../.." && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
export OMP_NUM_THREADS=1

# Hookean contact with m_eff = 1/2: omega0 = sqrt(2 k_n); e = exp(-gamma pi / (2 omega))
read -r GAMMA DT < <(/usr/bin/python3 -c "
import math
kn, e = 1e6, 0.9
w0 = math.sqrt(kn / 0.5)
gamma = -2 * w0 * math.log(e) / math.sqrt(math.pi**2 + math.log(e)**2)
w = math.sqrt(w0**2 - gamma**2 / 4)
print(gamma, math.pi / w / 50)")
PERIOD=$(/usr/bin/python3 -c "import math; print(2 * math.pi / 33.0)")

cat > "$W/in.narrow" <<LMP
units lj
atom_style sphere
boundary f f m
newton off
comm_modify vel yes
region box block 0 50 0 5 -0.2 60
create_box 1 box
# simple cubic lattice of spacing 1.1 above the floor: 44 x 4 x 17 = 2992 spheres
lattice sc 0.751314800901578
region bed block 0.5 45.5 0.5 4.5 0.5 17.5 units lattice
create_atoms 1 region bed
set type 1 diameter 1.0
set type 1 density 1.909859317102744
velocity all create 1.0 4928459 loop geom
pair_style gran/hooke 1e6 NULL ${GAMMA} NULL 0.0 0
pair_coeff * *
neighbor 0.2 bin
neigh_modify delay 0
fix integrate all nve/sphere
fix gravity all gravity 1.0 vector 0 0 -1
fix xwalls all wall/gran hooke 1e6 NULL ${GAMMA} NULL 0.0 0 xplane 0 50
fix ywalls all wall/gran hooke 1e6 NULL ${GAMMA} NULL 0.0 0 yplane 0 5
fix floor all wall/gran hooke 1e6 NULL ${GAMMA} NULL 0.0 0 zplane 0 NULL wiggle z 0.1 ${PERIOD}
timestep ${DT}
thermo 1000
run ${STEPS}
LMP
(cd "$W" && lmp -in in.narrow -log log.lammps > out.txt)
N=$(grep -m1 -oE 'Created [0-9]+ atoms' "$W/log.lammps" | grep -oE '[0-9]+')
LOOP=$(grep -m1 -oE 'Loop time of [0-9.e+-]+' "$W/log.lammps" | awk '{print $4}')
LMP_RATIO=$(/usr/bin/python3 -c "print($LOOP / ($STEPS * $DT))")

# ours: fluidise for 20 time units, then time 20 more (the resumed part), twice: with the
# standard observers of `granular run` (fields and columns sampled every 0.02, centre of
# mass), and with the engine alone, as LAMMPS runs here (thermo output only; ours keeps its
# energy series every 0.1)
BARE=(--set observe.fields=false --set observe.columns=false --set observe.com=false)
"$LF" granular run "$SRC/configs/granular/narrow_ebc.toml" --duration 20 --out "$W/ed" --quiet
"$LF" granular run --resume "$W/ed/RUN.h5" --duration 40 --quiet --json > "$W/ed.json"
"$LF" granular run "$SRC/configs/granular/narrow_ebc.toml" "${BARE[@]}" --duration 20 --out "$W/bare" --quiet
"$LF" granular run --resume "$W/bare/RUN.h5" --duration 40 --quiet --json > "$W/bare.json"
ratio() { /usr/bin/python3 -c "import json; j=json.load(open('$1')); print(j['wall_seconds'] / j['duration'])"; }
describe() { /usr/bin/python3 -c "import json; j=json.load(open('$1')); print(j['n_particles'], 'spheres,', j['events']['collisions'], 'collisions in', round(j['wall_seconds'],3), 's')"; }
ED_RATIO=$(ratio "$W/ed.json")
BARE_RATIO=$(ratio "$W/bare.json")
echo "machine: $(lscpu | grep 'Model name' | sed 's/Model name: *//'), $(getconf _NPROCESSORS_ONLN) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "lammps: N = $N, dt = $DT, $STEPS steps, loop time $LOOP s: $LMP_RATIO wall s per time unit"
echo "event-driven, standard observers: $(describe "$W/ed.json"): $ED_RATIO wall s per time unit"
echo "event-driven, engine alone: $(describe "$W/bare.json"): $BARE_RATIO wall s per time unit"
echo "ratio (lammps / event-driven), standard observers: $(/usr/bin/python3 -c "print(round($LMP_RATIO / $ED_RATIO, 1))")x"
echo "ratio (lammps / event-driven), engine alone: $(/usr/bin/python3 -c "print(round($LMP_RATIO / $BARE_RATIO, 1))")x"
