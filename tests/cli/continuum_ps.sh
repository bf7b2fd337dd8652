#!/usr/bin/env bash
# continuum ps against the paper's closed form (computed here in Python, independently),
# its table normalisation, and its HDF5 output opened by xarray with named axes.
set -eu
bin=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
"$bin" continuum ps --model cubic --eps 0.03 --eta 1e-4 --json --table "$d/t.csv" --out "$d/p.h5" >"$d/j.json"
/usr/bin/python3 - "$d" <<'PY'
import json, math, sys, csv
d = sys.argv[1]
j = json.load(open(f"{d}/j.json"))
eps, eta = 0.03, 1e-4
exact = math.sqrt((eps + math.sqrt(eps * eps + 2 * eta)) / 2)   # paper eq. (a_max)
assert j["model"] == "cubic" and j["eps"] == eps and j["D"] == eta, j
assert abs(j["mode"] - exact) < 1e-14 * exact, (j["mode"], exact)
rows = [r for r in csv.reader(l for l in open(f"{d}/t.csv") if not l.startswith("#"))][1:]
r = [float(a) for a, _ in rows]; p = [float(b) for _, b in rows]
area = sum((r[i + 1] - r[i]) * (p[i] + p[i + 1]) / 2 for i in range(len(r) - 1))
assert abs(area - 1) < 1e-3, area
import xarray as xr
ds = xr.open_dataset(f"{d}/p.h5", engine="h5netcdf")
assert "r" in ds.coords and ds["P_s"].dims == ("r",), ds
assert ds.attrs["model"] == "cubic" and "git_revision" in ds.attrs
print("continuum ps: mode", j["mode"], "closed form", exact, "table area", area)
PY
ls "$d" | grep -q partial && { echo "FAIL: a .partial file was left"; exit 1; }
exit 0
