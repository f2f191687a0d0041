#!/usr/bin/env python3
"""The 3D DEM's first wave against the paper's contact law (docs/model.md, "The first
contact's impedance in 3D").

For every scene of the 3D study (data/slab3d/scenes.csv) and every sample of its DEM
waveform (docs/slab3d/waveforms.csv: the 1 ms moving average of F_f, S and v every 1 ms
from the first contact), the effective loading speed

    V_eff = F_f / (rho v A'(S))          (seed paper Sect. 5.1: sigma = rho V_sigma v)

with the DEM's own S and v, A'(S) the block's footprint (the study's outline: the cap
R = 0.8 D, h = 0.175 D; the flat face's edge rounded by edge_radius_m), rho the
cushion's density. With the paper's contact V_eff would be one number per cushion (the
loading V_sigma). Printed per scene: V_eff against t, S/h and v until the DEM's peak of
F_f and a little after it (before the wave reflected from the slab is back), and a
summary line per scene.

    scripts/first_wave_3d.py [--scenes data/slab3d/scenes.csv]
                             [--waveforms docs/slab3d/waveforms.csv] [--id ID] [--summary]

Python 3 standard library only.
"""
import argparse
import csv
import math
import sys


def footprint(shape, D, S, R=0.0, h=0.0, re=0.0):
    """A'(S) [m^2] of the study's block of revolution at the penetration S [m]."""
    if S <= 0.0:
        return 0.0 if shape == "cap" else math.pi * (0.5 * D - re) ** 2
    if shape == "cap":
        b2 = 2.0 * R * S - S * S if S < h else (0.5 * D) ** 2
        return math.pi * min(b2, (0.5 * D) ** 2)
    # flat: the face D/2 - re wide at S = 0, the edge's quarter circle of radius re
    if S >= re:
        return math.pi * (0.5 * D) ** 2
    b = 0.5 * D - re + math.sqrt(max(0.0, re * re - (re - S) ** 2))
    return math.pi * b * b


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def loading_speeds(rows):
    """Per cushion the loading V_sigma of its flat block at first contact (the DEM's
    peak within 5 ms: F = rho V v0 A), as bench/finite_cushion_fit measures it; a
    cushion without one gets the mean of the others."""
    per = {}
    for r in rows:
        if r["shape"] != "flat" or not r["dem_peak_impact_N"]:
            continue
        if float(r["dem_time_to_peak_s"]) > 5e-3:
            continue
        D = float(r["D_m"])
        per[r["packing"]] = float(r["dem_peak_impact_N"]) / (
            float(r["density_kg_m3"]) * float(r["v0_m_s"]) * math.pi * D * D / 4.0)
    mean = sum(per.values()) / len(per)
    return {r["packing"]: per.get(r["packing"], mean) for r in rows}, per


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", default="data/slab3d/scenes.csv")
    ap.add_argument("--waveforms", default="docs/slab3d/waveforms.csv")
    ap.add_argument("--id", default="", help="only this scene (prefix)")
    ap.add_argument("--summary", action="store_true", help="only the summary lines")
    a = ap.parse_args()
    rows = read_rows(a.scenes)
    vs, measured = loading_speeds(rows)
    waves = {}
    for w in read_rows(a.waveforms):
        waves.setdefault(w["id"], []).append(w)
    print("# loading V_sigma per cushion (flat block at first contact):",
          ", ".join(f"{k} {v:.1f}" for k, v in sorted(measured.items())), "m/s")
    print("# id | V_load | t_pk [ms] | S_pk/h | v_pk/v0 | V_eff at the DEM peak | "
          "V_eff at S = h/2 | V_eff max before the peak | DEM/model(v0 path) at the peak")
    for r in rows:
        if a.id and not r["id"].startswith(a.id):
            continue
        if r["id"] not in waves:
            continue
        shape, D = r["shape"], float(r["D_m"])
        R = float(r["cap_radius_m"] or 0.0)
        h = float(r["cap_height_m"] or 0.0)
        re = float(r["edge_radius_m"] or 0.0)
        rho, v0 = float(r["density_kg_m3"]), float(r["v0_m_s"])
        t_pk = float(r["dem_time_to_peak_s"])
        hh = h if shape == "cap" else re
        out = []
        for w in waves[r["id"]]:
            t, F = float(w["t_s"]), float(w["impact_force_avg_N"])
            S, v = float(w["penetration_m"]), float(w["velocity_m_s"])
            A = footprint(shape, D, S, R, h, re)
            veff = F / (rho * v * A) if v > 0.1 and A > 0 else float("nan")
            out.append((t, F, S, v, A, veff))
        # the sample nearest the DEM's peak and the one nearest S = h/2
        pk = min(out, key=lambda x: abs(x[0] - t_pk))
        half = min(out, key=lambda x: abs(x[2] - 0.5 * hh)) if hh > 0 else pk
        before = [x[5] for x in out if x[0] <= t_pk + 1e-9 and not math.isnan(x[5])]
        vload = vs[r["packing"]]
        print(f"{r['id']} | {vload:.1f} | {1e3 * t_pk:.1f} | {pk[2] / hh if hh else 0:.2f} | "
              f"{pk[3] / v0:.2f} | {pk[5]:.1f} | {half[5]:.1f} | "
              f"{max(before) if before else float('nan'):.1f} | {pk[5] / vload:.3f}")
        if a.summary:
            continue
        for (t, F, S, v, A, veff) in out:
            if t > max(2.0 * t_pk, t_pk + 6e-3):
                break
            print(f"    t {1e3 * t:5.1f} ms  F {F * 1e-3:7.0f} kN  S {S:.3f} m (S/h {S / hh if hh else 0:.2f})"
                  f"  v {v:5.2f}  A' {A:.3f}  V_eff {veff:6.1f}  /V_load {veff / vload:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
