#!/usr/bin/env bash
# granular sweep on the tiny sweep (configs/sweeps/tiny.toml): the summary has exactly the
# documented columns and one row per point; a second start skips every finished point;
# a sweep stopped early (shorter duration) and extended from its checkpoints gives the
# same summary as one run straight through (bit-identical trajectories and observables);
# --summary-only summarises the finished points of a larger plan and runs none; an axis
# (sweep.axes) over drive.amplitude runs each point with its value, one branch per value; a
# continuation sweep (sweep.continuation) starts each point from its neighbour's end.
set -eu
bin=$1
src=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/full" --json --workers 2 >"$d/full.json" 2>/dev/null
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/full" --json >"$d/again.json" 2>/dev/null
# a point whose newest checkpoint was torn (a byte flipped in the chunk of /energy/t that
# holds its last rows; sampled every 1e-4, so the checkpoints at 1.5 and 2 end in different
# chunks): the extended sweep resumes it from the previous checkpoint instead of failing
torn_set='sweep.set=["box.lx=20.0", "particles.layers=4.0", "observe.transient=0.5", "observe.block_dt=0.5",
  "observe.column_dt=0.05", "run.checkpoint_every=0.5", "run.energy_dt=1e-4"]'
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/torn" --set sweep.duration=2.0 --set "$torn_set" \
  --json >/dev/null 2>&1
/usr/bin/python3 - "$d/torn/ebc_w30.0000_s0/RUN.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    d = f["energy/t"]
    assert f["checkpoint"].attrs["t"] == 2.0 and d.shape[0] == 20001, (f["checkpoint"].attrs["t"], d.shape)
    info = d.id.get_chunk_info_by_coord((16384,))
    at = info.byte_offset + info.size // 2
with open(sys.argv[1], "r+b") as g:
    g.seek(at); b = g.read(1); g.seek(at); g.write(bytes([b[0] ^ 0x04]))
PY
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/torn" --set sweep.duration=2.5 --set "$torn_set" \
  --json >"$d/torn.json" 2>"$d/torn.err"
grep -q "ebc_w30.0000_s0: .*/energy/t is damaged.*resumed from the previous checkpoint instead" "$d/torn.err" \
  || { echo "torn checkpoint: $(cat "$d/torn.err")" >&2; exit 1; }
# --summary-only where nothing has finished: exit 2, nothing written
set +e
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/none" --summary-only 2>"$d/none.err"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "--summary-only with nothing finished: exit $rc" >&2; exit 1; }
grep -q "none of the 2 points" "$d/none.err" || { echo "message: $(cat "$d/none.err")" >&2; exit 1; }
[ ! -e "$d/none" ] || { echo "--summary-only with nothing finished left $d/none" >&2; exit 1; }
# --summary-only: a plan with a third point, never run, is summarised from the two finished
cp -r "$d/full" "$d/more"
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/more" --set 'sweep.omega=[30.0, 40.0, 50.0]' \
  --summary-only --json >"$d/more.json" 2>/dev/null
# stopped at t = 6, then extended to the sweep's 15
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/part" --set sweep.duration=6.0 --json >/dev/null 2>&1
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/part" --json >"$d/ext.json" 2>/dev/null
# an axis over drive.amplitude: twice the points, each run with its own A, one branch each
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/axes" --set 'sweep.axes=["drive.amplitude = [0.1, 0.2]"]' \
  --json >"$d/axes.json" 2>/dev/null
# a continuation sweep, both ways: each point after the first of its chain starts from its
# neighbour's final state, with the shorter transient; started again, it skips every point
cont=(--set 'sweep.continuation="both"' --set sweep.continued_transient=0.5)
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/cont" "${cont[@]}" --json >"$d/cont.json" 2>/dev/null
"$bin" granular sweep "$src/configs/sweeps/tiny.toml" --out "$d/cont" "${cont[@]}" --json >"$d/cont2.json" 2>/dev/null
/usr/bin/python3 - "$d" <<'PY'
import json, sys, csv, h5py, os
d = sys.argv[1]
c = json.load(open(f"{d}/cont.json"))
# tiny.toml: omega 30 and 40, observe.transient = 2: one continued point per chain
assert c["continuation"] == {"direction": "both", "chains": 2, "continued_points": 2, "transient_fresh": 2.0,
                             "transient_continued": 0.5, "time_units_saved": 3.0}, c["continuation"]
assert set(c["transitions"]) == {"ebc up", "ebc down"}, c["transitions"].keys()
# the same beside the summary, for the report
assert json.load(open(f"{d}/cont/continuation.json")) == c["continuation"]
for name, prev in (("ebc_up_w40.0000_s0", "ebc_up_w30.0000_s0"), ("ebc_down_w30.0000_s0", "ebc_down_w40.0000_s0")):
    with h5py.File(f"{d}/cont/{name}/RUN.h5", "r") as f:
        assert f.attrs["started_from"] == os.path.realpath(f"{d}/cont/{prev}/RUN.h5"), (f.attrs["started_from"], prev)
        assert "transient = 0.5" in f["scene"][()].decode(), name
    r = json.load(open(f"{d}/cont/{name}/result.json"))
    assert r["started_from"] == prev and r["branch"] == "ebc " + name.split("_")[1], r
for name in ("ebc_up_w30.0000_s0", "ebc_down_w40.0000_s0"):
    with h5py.File(f"{d}/cont/{name}/RUN.h5", "r") as f:
        assert "started_from" not in f.attrs, name
c2 = json.load(open(f"{d}/cont2.json"))
assert c2["run_here"] == 0 and c2["skipped_here"] == 4, c2
# sweep.axes: the amplitude each point's run recorded (its analysis reads the run's stored
# scene) is its axis value, the summary carries the axis as a column, and each branch's
# transition line has its own A
ax = list(csv.DictReader([l for l in open(f"{d}/axes/summary.csv") if not l.startswith("#")]))
assert len(ax) == 4, ax
for r in ax:
    res = json.load(open(f"{d}/axes/drive.amplitude-{r['drive.amplitude']}_ebc_w{float(r['omega']):.4f}_s0/result.json"))
    assert res["amplitude"] == float(r["drive.amplitude"]) == float(r["amplitude"]), (res["amplitude"], r)
    assert r["branch"] == f"ebc drive.amplitude={r['drive.amplitude']}", r["branch"]
    assert abs(float(r["C_star"]) - float(r["C_mean"]) / (float(r["amplitude"]) * float(r["omega"]))) < 1e-8
assert sorted(r["drive.amplitude"] for r in ax) == ["0.1", "0.1", "0.2", "0.2"]
tr = list(csv.DictReader(open(f"{d}/axes/transition.csv")))
assert sorted((t["branch"], t["A"]) for t in tr if t["reading"] == "field") == [
    ("ebc drive.amplitude=0.1", "0.1"), ("ebc drive.amplitude=0.2", "0.2")], tr
# the registry's columns (common/summary_columns.cpp), the paper's quantities among them
cols = ("omega,eps,boundary,branch,seed,seed_index,amplitude,lx,C_mean,C_err,C_star,C_star_err,C_t_mean,C_t_err,C_t_star,"
        "C_t_star_err,tau_v,tau_v_err,tau_v_resolved,k_c,k_c_err,k_c_edge,S_m,S_m_err,A_c_mean,A_c_err,A_c_std,A_c_tau,"
        "A_col_mean,A_flux_mean,A_height_mean,A_lx_mean,A_w_mean,A_w_err,lfo_frequency,t,wall_seconds,events").split(",")
lines = [l for l in open(f"{d}/full/summary.csv") if not l.startswith("#")]
rows = list(csv.DictReader(lines))
assert list(rows[0].keys()) == cols, list(rows[0].keys())
assert [float(r["omega"]) for r in rows] == [30.0, 40.0], rows
assert all(r["boundary"] == "ebc" and int(r["events"]) > 0 for r in rows)
for r in rows:
    assert abs(float(r["C_star"]) - float(r["C_mean"]) / (0.1 * float(r["omega"]))) < 1e-8 * float(r["C_star"])
a = json.load(open(f"{d}/again.json"))
assert a["run_here"] == 0 and a["skipped_here"] == 2, a
t = json.load(open(f"{d}/torn.json"))
assert t["finished"] == 2 and t["resumed_here"] == 2, t
m = json.load(open(f"{d}/more.json"))
assert (m["points"], m["finished"], m["missing"], m["run_here"]) == (3, 2, 1, 0), m
import os
assert not any("50" in n for n in os.listdir(f"{d}/more")), os.listdir(f"{d}/more")
more = list(csv.DictReader([l for l in open(f"{d}/more/summary.csv") if not l.startswith("#")]))
assert [r["omega"] for r in more] == [r["omega"] for r in rows] and [r["A_c_mean"] for r in more] == [r["A_c_mean"] for r in rows]
e = json.load(open(f"{d}/ext.json"))
assert e["resumed_here"] == 2, e
ext = list(csv.DictReader([l for l in open(f"{d}/part/summary.csv") if not l.startswith("#")]))
for r, s in zip(rows, ext):
    for k in cols:
        if k != "wall_seconds":
            assert r[k] == s[k], (k, r[k], s[k])
import h5py
with h5py.File(f"{d}/full/summary.h5", "r") as f:
    for k in cols: assert k in f, k
    assert list(f["omega"][...]) == [30.0, 40.0]
    # boundary is text in .h5 as in CSV, and every column carries its units
    assert [b.decode() if isinstance(b, bytes) else b for b in f["boundary"][...]] == ["ebc", "ebc"], f["boundary"][...]
    assert all(f[k].attrs.get("description") for k in cols)
    assert [int(v) for v in f["tau_v_resolved"][...]] == [int(r["tau_v_resolved"]) for r in rows]
    for k in ("A_c_mean", "C_t_mean"):
        assert all(abs(float(r[k]) - v) <= 1e-9 * abs(v) for r, v in zip(rows, f[k][...])), k
print("granular sweep: 2 points, skip and extend-from-checkpoint reproduce the summary")
PY
exit 0
