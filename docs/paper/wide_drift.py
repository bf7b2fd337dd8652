#!/usr/bin/python3
"""Why S(k)'s maximum sits at the box's longest mode in the wide box (docs/paper/wide.md).

Usage: /usr/bin/python3 docs/paper/wide_drift.py RUN.h5 [RUN.h5 ...]

For each run file, from its columns n(x, t) (particles per d-wide column): S(k) over the whole
run, the paper's definition (1/N) <|n^(k,t) - <n^(k,t)>_t|^2>_t at the harmonics k = m / l_x,
written here with numpy's FFT independently of the analysis; S(k) over nine equal blocks (the
block's own time mean subtracted); and the left-right mass imbalance (spheres in x < l_x/2
minus those in x > l_x/2) averaged over each fifth of the run. Prints one block per run.
"""
import sys

import h5py
import numpy as np


def S(n, N):
    nh = np.fft.rfft(n, axis=1)
    d = nh - nh.mean(axis=0)
    return (np.abs(d) ** 2).mean(axis=0) / N


def main(paths):
    for path in paths:
        with h5py.File(path, "r") as f:
            n = f["columns/n"][:].astype(float)
            t = f["columns/t"][:]
        N, nx = n[0].sum(), n.shape[1]
        k = np.arange(nx // 2 + 1) / nx  # column width d = 1: l_x = nx
        top = min(len(k) - 1, int(0.1 * nx))  # k <= 0.1, the analysis' k_max
        s = S(n, N)
        m = np.argmax(s[1:top + 1]) + 1
        m2 = np.argmax(s[4:top + 1]) + 4  # from k = 4 / l_x (0.01 in the wide box)
        print(f"{path}: t {t[0]:.0f}-{t[-1]:.0f}; whole run: max S at k = {k[m]:.4f} (S = {s[m]:.2f}), "
              f"S(1/l_x) = {s[1]:.2f}; from k = {k[4]:.4f}: max at {k[m2]:.4f} (S = {s[m2]:.2f})")
        B = 9
        L = len(t) // B
        rows = []
        for b in range(B):
            sb = S(n[b * L:(b + 1) * L], N)
            mb = np.argmax(sb[1:top + 1]) + 1
            rows.append(f"{k[mb]:.4f}/{sb[mb]:.1f}/{sb[1]:.2f}")
        print(f"  blocks of {L * (t[1] - t[0]):.0f} units, k_c/S_m/S(1/l_x): " + " ".join(rows))
        half = n[:, :nx // 2].sum(1) - n[:, nx // 2:].sum(1)
        q = len(half) // 5
        print("  left-right imbalance per fifth of the run: " +
              " ".join(f"{half[i * q:(i + 1) * q].mean():.0f}" for i in range(5)) + f" (std {half.std():.0f})")


if __name__ == "__main__":
    main(sys.argv[1:])
