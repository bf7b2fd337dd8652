#!/usr/bin/env python3
"""Keep what the report reads from a sweep point's RUN.analysis.h5, small enough to commit.

    scripts/point_samples.py POINT/RUN.analysis.h5 OUT.h5

The run files of a paper sweep are 70-180 MB a point and stay out of the repository. The
report needs, per point, the particles' A_c(t) (histogram and maximum likelihood), S(k) on
the harmonics and on the continuous k, and the point's scalars (omega, boundary, seed, ...)
as root attributes. They are copied unchanged (float64, so the likelihood sees the same
numbers), compressed with shuffle + deflate, with a note naming the source file.
"""
import sys

import h5py

KEEP = ("A_c", "t_A", "k", "S", "k_fine", "S_fine", "hist_edges", "hist_density", "hist_counts")


def main(src, dst):
    with h5py.File(src, "r") as f, h5py.File(dst, "w") as g:
        for name in KEEP:
            if name not in f:
                continue
            d = f[name]
            g.create_dataset(name, data=d[...], shuffle=True, compression="gzip", compression_opts=9,
                             chunks=True if d.size > 1024 else None)
            for k, v in d.attrs.items():
                g[name].attrs[k] = v
        for k, v in f.attrs.items():
            g.attrs[k] = v
        if "scene" in f:
            g.create_dataset("scene", data=f["scene"][()])
        g.attrs["extracted_from"] = src
        g.attrs["extracted_by"] = "scripts/point_samples.py (the datasets the report reads, unchanged)"


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
