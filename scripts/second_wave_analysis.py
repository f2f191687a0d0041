#!/usr/bin/env python3
"""The 3D second wave on the block: the DEM's against the finite cushion's (docs/model.md,
"The returning wave's path").

    scripts/second_wave_analysis.py build/release/bench/finite_cushion_fit [--chi3d X ...]

Reads the DEM's read-out waveforms (docs/slab3d/waveforms.csv, the 1 ms moving average
sampled every 1 ms) and scenes (data/slab3d/scenes.csv), applies the DEM's rule
(docs/dem.md: after the overall peak, the first minimum followed by a rise of 10 % of the
peak is the trough; the second peak the largest value after it up to the first fall of 10 %
of the peak below it) to both the DEM's F_f and the model's (finite_cushion_fit --dump, the
same read-out every 1 ms), and prints per scene with a second wave in either: the trough,
the second peak, the rise from the trough over the first peak (the rule needs 0.10), F_t's
peak time, and 2T/Vσ (the cushion's loading Vσ as finite_cushion_fit measures it: ρ Vσ v0 A
on the cushion's flat block peaking within 5 ms, else the mean of the others).
Extra arguments go to finite_cushion_fit (e.g. --chi3d 0.3). No file is written.
"""
import csv
import subprocess
import sys
from collections import defaultdict

SCENES = "data/slab3d/scenes.csv"
WAVEFORMS = "docs/slab3d/waveforms.csv"


def rule(times, forces):
    """(trough time, second time, rise over peak) by the DEM's rule; None without a trough.
    The rise is the largest value after the trough (up to the 10 % fall) less the trough."""
    if len(forces) < 3:
        return None
    peak = max(range(len(forces)), key=lambda i: forces[i])
    rise = 0.1 * forces[peak]
    low, trough = peak, None
    for i in range(peak + 1, len(forces)):
        if forces[i] < forces[low]:
            low = i
        elif forces[i] >= forces[low] + rise:
            trough = low
            break
    if trough is None:  # no second wave: report the largest rise after the running minimum
        best, low = 0.0, peak
        for i in range(peak + 1, len(forces)):
            low = i if forces[i] < forces[low] else low
            best = max(best, forces[i] - forces[low])
        return (None, None, best / forces[peak])
    top = trough
    for i in range(trough + 1, len(forces)):
        if forces[i] > forces[top]:
            top = i
        elif forces[i] < forces[top] - rise:
            break
    return (times[trough], times[top], (forces[top] - forces[trough]) / forces[peak])


def dem_waveforms():
    w = defaultdict(lambda: ([], [], []))
    with open(WAVEFORMS) as f:
        for r in csv.DictReader(f):
            t, ff, ft = w[r["id"]]
            t.append(float(r["t_s"]) * 1e3)
            ff.append(float(r["impact_force_avg_N"]) * 1e-3)
            ft.append(float(r["transmitted_dynamic_avg_N"]) * 1e-3)
    return w


def model_waveforms(fit, extra, ids):
    w = {}
    for i in ids:
        out = subprocess.run([fit, "--skip-2d", "--scenes3d", SCENES, "--dump", i] + extra,
                             check=True, capture_output=True, text=True).stdout
        t, ff, ft = [], [], []
        for line in out.splitlines():
            p = line.split()
            if len(p) >= 9 and p[0] == i and p[2] == "ms":
                t.append(float(p[1])), ff.append(float(p[4])), ft.append(float(p[7]))
        w[i] = (t, ff, ft)
    return w


def loading_speeds(scenes):
    """Per packing the loading Vσ [m/s] of finite_cushion_fit (ε_r = 0 in 3D)."""
    by_packing = {}
    for r in scenes.values():
        if r["shape"] == "flat" and float(r["dem_time_to_peak_s"]) <= 5e-3:
            area = 3.141592653589793 * float(r["D_m"]) ** 2 / 4.0
            by_packing.setdefault(r["packing"], float(r["dem_peak_impact_N"]) / (
                float(r["density_kg_m3"]) * float(r["v0_m_s"]) * area))
    mean = sum(by_packing.values()) / len(by_packing)
    return lambda packing: by_packing.get(packing, mean)


def fmt(x):
    return "–" if x is None else f"{x:.1f}"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    fit, extra = sys.argv[1], sys.argv[2:]
    with open(SCENES) as f:
        scenes = {r["id"]: r for r in csv.DictReader(f) if r["dem_peak_impact_N"]}
    speed = loading_speeds(scenes)
    dem = dem_waveforms()
    ids = [i for i in scenes if i in dem]
    model = model_waveforms(fit, extra, ids)
    print("| scene | 2T/Vσ [ms] | DEM trough / 2nd [ms] | DEM rise | DEM 2nd (scenes.csv) | "
          "DEM F_t peak [ms] | model trough / 2nd [ms] | model rise | model F_t peak [ms] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for i in ids:
        r = scenes[i]
        d, m = rule(dem[i][0], dem[i][1]), rule(model[i][0], model[i][1])
        listed = float(r["second_wave_time_s"]) * 1e3 if r["second_wave_found"] == "1" else None
        if d[1] is None and m[1] is None and listed is None:
            continue
        trip = 2e3 * float(r["T_m"]) / speed(r["packing"])
        ft_d = dem[i][0][max(range(len(dem[i][2])), key=lambda k: dem[i][2][k])]
        ft_m = model[i][0][max(range(len(model[i][2])), key=lambda k: model[i][2][k])]
        print(f"| {i} | {trip:.1f} | {fmt(d[0])} / {fmt(d[1])} | {d[2]:.3f} | {fmt(listed)} | "
              f"{ft_d:.1f} | {fmt(m[0])} / {fmt(m[1])} | {m[2]:.3f} | {ft_m:.1f} |")


if __name__ == "__main__":
    main()
