# series_bytes.py RUN.h5...: bytes stored by the growing series (datasets with an unlimited
# first axis, or for an old file every dataset under /columns /fields /com /energy whose
# first axis is a time axis), allocated storage as HDF5 reports it.
import sys, h5py
for p in sys.argv[1:]:
    f = h5py.File(p, "r")
    tot = {}
    def v(name, o):
        if not isinstance(o, h5py.Dataset) or name.startswith("checkpoint"): return
        grow = o.maxshape and o.maxshape[0] is None
        old = o.ndim >= 1 and name.split("/")[-1] in ("t", "n", "vz", "z_cm", "z_cm_floor", "kinetic", "potential",
              "floor_work", "dissipated", "temperature", "window_t", "window_samples", "window_n", "window_vx",
              "window_vz", "window_count", "block_t", "block_samples", "block_vz", "block_count") and not name.startswith("fields/") or name.startswith("fields/window") or name.startswith("fields/block")
        if grow or (not any(d.maxshape and d.maxshape[0] is None for d in [o]) and old and o.shape[0] > 100 if name.startswith("columns") or name.startswith("com") or name.startswith("energy") else old):
            tot[name] = o.id.get_storage_size()
    f.visititems(v)
    print(p, "series bytes", sum(tot.values()), "t", f.attrs["t"])
