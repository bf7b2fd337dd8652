#!/usr/bin/env python3
"""The tables of docs/validation/paper/narrow_B.md, from the committed files alone.

    scripts/paper_tables.py docs/validation/paper/narrow_ebc [out/paper/narrow/report/report_data.json]

Reads DIR/summary.csv, DIR/transition.csv, DIR/fit_paper.json, DIR/fit_free_scale.json and,
when given, the report's data (xi, the particles' P_s: MLE, lambda, L1 distances), and prints
Markdown: the points (two seeds at one omega on one line each), the transition, the fits of
<A_c>(eps), xi, and the P_s table. Nothing is computed here that the program did not write,
except averages of the seeds for the <A_c> rise.
"""
import csv
import json
import math
import os
import sys


def num(x, f="{:.3g}"):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return "–"
    return "–" if not math.isfinite(v) else f.format(v)


def rows_of(path):
    with open(path) as fh:
        return list(csv.DictReader(l for l in fh if not l.startswith("#")))


def tau(w, r):
    t = num(w * float(r["tau_v"]), "{:.1f}")
    return t if t == "–" else f"{t} ± {num(w * float(r['tau_v_err']), '{:.1f}')}"


def points(d):
    rows = rows_of(os.path.join(d, "summary.csv"))
    print("| ω | seed | ε | C* | ⟨C(t)⟩/Aω | ωτ_v | resolved | k_c | S_m | ⟨A_c⟩ | ⟨A_lx⟩ | ⟨A_w⟩ | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        w = float(r["omega"])
        print(f"| {w:g} | {r['seed_index']} | {num(r['eps'], '{:+.4f}')} | {num(r['C_star'], '{:.3f}')} "
              f"| {num(r['C_t_star'], '{:.3f}')} | {tau(w, r)} | {'yes' if r['tau_v_resolved'] == '1' else 'no'} "
              f"| {num(r['k_c'], '{:.4f}')} | {num(r['S_m'], '{:.2f}')} | {num(r['A_c_mean'], '{:.4f}')} "
              f"| {num(r['A_lx_mean'], '{:.4f}')} | {num(r['A_w_mean'], '{:.4f}')} | {num(r['wall_seconds'], '{:.0f}')} |")
    total = sum(float(r["wall_seconds"]) for r in rows)
    units = sum(float(r["t"]) for r in rows)
    print(f"\n{len(rows)} runs, {units:.0f} time units, {total / 3600:.2f} core-hours of wall time "
          f"({1000 * total / units:.1f} ms per time unit).")
    # the rise of <A_c>: seed means at the smallest and the largest eps
    by = {}
    for r in rows:
        by.setdefault(float(r["omega"]), []).append(float(r["A_c_mean"]))
    lo, hi = min(by), max(by)
    a_lo, a_hi = sum(by[lo]) / len(by[lo]), sum(by[hi]) / len(by[hi])
    print(f"⟨A_c⟩ at ω = {lo:g}: {a_lo:.4f}; at ω = {hi:g}: {a_hi:.4f}; ratio {a_hi / a_lo:.1f}.")


def transition(d):
    rows = rows_of(os.path.join(d, "transition.csv"))
    print("| reading | two-line ω_c | ω_1 | ω_2 | δω | ⟨C⟩_t = Aω at | ε taken from |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['reading']} | {num(r['omega_c_lines'], '{:.3f}')} | {num(r['omega_1'], '{:.3f}')} "
              f"| {num(r['omega_2'], '{:.3f}')} | {num(r['delta_omega'], '{:.3f}')} "
              f"| {num(r['omega_cross'], '{:.3f}')} | {r['eps_from'] or ''} |")
    lo, hi = (float(rows[0].get(k, "nan") or "nan") for k in ("band_lo", "band_hi"))
    if rows and math.isfinite(lo) and math.isfinite(hi):
        print(f"\nBistable band (runs classified by S_m): [{lo:g}, {hi:g}], width {hi - lo:.2f}, "
              f"centre {0.5 * (lo + hi):.3f}.")
    h = {k: float(rows[0].get(k, "nan") or "nan") for k in ("omega_half", "omega_half_err", "width", "width_err")}
    if rows and math.isfinite(h["omega_half"]):
        print(f"P(rolls) = 1/2 at ω_half = {h['omega_half']:.3f} ± {h['omega_half_err']:.3f}, logistic width "
              f"{h['width']:.3f} ± {h['width_err']:.3f}; ε from {rows[0]['eps_from']}.")


def fits(d):
    print("| convention | model | η or σ | bootstrap error | scale s | ω_c | χ²/dof | AIC | |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, label in (("fit_paper.json", "paper (a = A_c)"), ("fit_free_scale.json", "free scale (a = s A_c)"),
                        ("fit_free_omega_c.json", "paper, ω_c fitted"),
                        ("fit_free_omega_c_free-scale.json", "free scale, ω_c fitted")):
        p = os.path.join(d, name)
        if not os.path.exists(p):
            print(f"| {label} | no fit | | | | | | | |")
            continue
        j = json.load(open(p))
        for m, k in (("cubic", "eta"), ("quintic", "sigma")):
            if m not in j:
                continue
            f = j[m]
            s = f"{num(f.get('scale'))} ± {num(f.get('scale_err'), '{:.2g}')}" if "scale" in f else "1"
            print(f"| {label} | {m} | {num(f.get(k))} ± {num(f.get(k + '_err'), '{:.2g}')} "
                  f"| {num(f.get(k + '_err_bootstrap'), '{:.2g}')} | {s} "
                  f"| {num(f.get('omega_c'), '{:.2f}') if 'omega_c' in f else 'from ε'} "
                  f"| {num(f.get('chi2_dof'), '{:.3g}')} "
                  f"| {num(f.get('aic'), '{:.4g}')} | {'preferred' if j.get('preferred') == m else ''} |")


def report(rd):
    d = json.load(open(rd))
    for t in d.get("tau_fits", []):
        print(f"ξ ({t['label']}): {num(t.get('xi'), '{:.3f}')} ± {num(t.get('xi_err'), '{:.3f}')} on {t.get('n')} "
              f"resolved points, |ε| from {min(abs(e) for e in t['eps']):.3f} to {max(abs(e) for e in t['eps']):.3f} "
              f"({t.get('unresolved_left_out')} unresolved left out).")
    print()
    dist = {r["input"]: r for r in d["ps"].get("distances", [])}
    print("| point | ε | n_eff | preferred (ΔAIC) | cubic ε′, η′ | quintic ε′, σ′ | λ cubic | λ quintic "
          "| L1 floor | L1 cubic | L1 quintic | L1 Langevin | L1 SH (mean units) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for m in d["ps"].get("mle", []):
        inp = m["input"]
        if inp not in dist:
            continue  # the SH runs' own fits
        r, x = m["result"], dist[inp]
        c, q = r.get("cubic", {}), r.get("quintic", {})
        pref = r.get("preferred", "")
        daic = abs(c["aic"] - q["aic"]) if c and q else float("nan")
        lam = m.get("lambda", {})
        sh = ", ".join(f"{num(s.get('L1_mean_units'), '{:.2f}')} ({os.path.basename(s['file'])})" for s in x.get("sh", []))
        print(f"| {os.path.basename(inp.split(':')[0])} | {num(m.get('eps_point'), '{:+.3f}')} | {num(x.get('n_eff'), '{:.0f}')} "
              f"| {pref or 'none'} ({num(daic, '{:.1f}')}) | {num(c.get('eps'))} ± {num(c.get('eps_err'), '{:.1g}')}, {num(c.get('eta'))} "
              f"| {num(q.get('eps'))} ± {num(q.get('eps_err'), '{:.1g}')}, {num(q.get('sigma'))} "
              f"| {num(lam.get('cubic'))} | {num(lam.get('quintic'))} | {num(x.get('noise_floor_all'), '{:.2f}')}–{num(x.get('noise_floor'), '{:.2f}')} "
              f"| {num(x.get('exact_cubic'), '{:.2f}')} | {num(x.get('exact_quintic'), '{:.2f}')} "
              f"| {num(x.get('langevin_L1'), '{:.2f}')} | {sh} |")


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    d = sys.argv[1]
    print("### Points\n")
    points(d)
    print("\n### Transition\n")
    transition(d)
    print("\n### Fits of ⟨A_c⟩(ε)\n")
    fits(d)
    if len(sys.argv) == 3:
        print("\n### τ_v and the particles' P_s\n")
        report(sys.argv[2])


if __name__ == "__main__":
    main()
