#!/usr/bin/env python3
"""The heavy slow blocks of the 3D DEM study against the finite-cushion model.

For each scene (default: the 3D study's blocks of 5 t and more at 10 m/s) from its DEM
waveform (docs/slab3d/waveforms.csv: F_f, F_t over static, S, v per ~1 ms):

- the sand's resistance on the block from its motion, R(t) = M (g - a), a = dv/dt by
  central differences (the block's equation, seed paper Sect. 5.1: M dv/dt = M g - F_f), and
  the DEM's own contact force F_f beside it (the two agree where the samples resolve a);
- the phases: the block decelerating (R > M g), falling at about g (R < 0.1 M g), its
  deepest S; each time also in round trips t / (2 T / V), V the cushion's measured main-front
  speed (scenes.csv wave_speed_m_s);
- with --model BIN (bench/finite_cushion_fit), the model's S, v and its static parts
  R_s + R_b at the same times (its --dump), on the committed constants.

    scripts/heavy_resistance.py [--model build/release/bench/finite_cushion_fit] [ID ...]
    scripts/heavy_resistance.py --turned
    scripts/heavy_resistance.py --bounce [--model build/release/bench/finite_cushion_fit]

--bounce: every scene's cushion momentum p_c = integral of (F_f - F_t) dt (Newton's second law on
the cushion between the block and the slab, F_t over the static load so the weights cancel; down
positive), its upward extreme (the cushion's bounce: F_t back down to F_f) in M v0, its time and
the block's v / v0 then; with --model the same from the model's F_f and F_t, and the model's
block's turn (docs/model.md, "Heavy slow blocks: the cushion's bounce").

Prints plain text (docs/model.md, "Heavy slow blocks", quotes its figures). SI inside; kN, ms
at the print only.
"""
import argparse
import csv
import os
import subprocess
import sys

G = 9.80665  # [m/s^2]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read_scenes(path):
    with open(path, newline="") as f:
        return {r["id"]: r for r in csv.DictReader(f)}


def read_waveforms(path):
    out = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            out.setdefault(r["id"], []).append(
                (float(r["t_s"]), float(r["impact_force_avg_N"]),
                 float(r["transmitted_dynamic_avg_N"]), float(r["penetration_m"]),
                 float(r["velocity_m_s"])))
    return out


def dump_fields(binary, scene_id):
    """The fields of each line of the model's --dump of one scene (finite_cushion_fit)."""
    cmd = [binary, "--skip-2d", "--scenes3d", os.path.join(ROOT, "data/slab3d/scenes.csv"),
           "--dump", scene_id]
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return [p for p in (line.split() for line in text.splitlines())
            if len(p) >= 20 and p[0] == scene_id and p[2] == "ms"]


def model_forces(binary, scene_id):
    """The model's samples of one scene: (t [s], F_f [N], F_t [N], v [m/s])."""
    return [(float(p[1]) * 1e-3, float(p[4]) * 1e3, float(p[7]) * 1e3, float(p[13]))
            for p in dump_fields(binary, scene_id)]


def cushion_bounce(samples):
    """p_c = integral of (F_f - F_t) dt over (t, F_f, F_t, v) samples: its most upward value
    [N s], its time [s] and v [m/s] then; and the block's first turn (v <= 0) [s] (None)."""
    pc, t_prev, low = 0.0, 0.0, (0.0, 0.0, 0.0)
    for t, ff, ft, v in samples:
        pc += (ff - ft) * (t - t_prev)
        t_prev = t
        if pc < low[0]:
            low = (pc, t, v)
    turn = next((t for t, _, _, v in samples if v <= 0.0), None)
    return low, turn


def bounce(scenes, waves, binary):
    print("  scene                          DEM: p_c min/(M v0)  at [ms]  v/v0 | "
          "model: p_c min/(M v0)  at [ms]  v/v0  turn [ms]")
    for i, wave in waves.items():
        M, v0 = float(scenes[i]["M_kg"]), float(scenes[i]["v0_m_s"])
        (pc, t, v), _ = cushion_bounce([(r[0], r[1], r[2], r[4]) for r in wave])
        line = f"  {i:30s} {pc / (M * v0):+8.3f} {t * 1e3:12.1f} {v / v0:+6.2f}"
        if binary:
            (mpc, mt, mv), turn = cushion_bounce(model_forces(binary, i))
            line += (f" | {mpc / (M * v0):+8.3f} {mt * 1e3:12.1f} {mv / v0:+6.2f} "
                     f"{turn * 1e3 if turn is not None else float('nan'):8.1f}")
        print(line)


def model_dump(binary, scene_id):
    """The model's samples of one scene: t [s] -> (S [m], v [m/s], R_s + R_b [N], F_f [N])."""
    return [(float(p[1]) * 1e-3, float(p[10]), float(p[13]),
             (float(p[16]) + float(p[19])) * 1e3, float(p[4]) * 1e3)
            for p in dump_fields(binary, scene_id)]


def nearest(rows, t):
    return min(rows, key=lambda r: abs(r[0] - t)) if rows else None


def analyse(scene, wave, model, every):
    M, T = float(scene["M_kg"]), float(scene["T_m"])
    V = float(scene["wave_speed_m_s"])
    trip = 2.0 * T / V
    print(f"== {scene['id']}: M {M / 1e3:g} t, v0 {float(scene['v0_m_s']):g} m/s, T {T:g} m, "
          f"Pi {float(scene['pulse_ratio']):.2f}; M g {M * G / 1e3:.0f} kN; "
          f"round trip 2T/V {trip * 1e3:.1f} ms (V {V:.0f} m/s)")
    print("   t [ms]  t/trip  DEM F_f  R=M(g-a)  F_t    S [m]  v [m/s] | model S   v    R_s+R_b  F_f")
    phase_fall, phase_dec, fall_start, fall_end = [], [], None, None
    for i in range(1, len(wave) - 1):
        t, ff, ft, S, v = wave[i]
        a = (wave[i + 1][4] - wave[i - 1][4]) / (wave[i + 1][0] - wave[i - 1][0])
        R = M * (G - a)
        if R > M * G:
            phase_dec.append(t)
        if R < 0.1 * M * G and v > 0.0:
            phase_fall.append(t)
        if i % every == 0:
            line = (f"  {t * 1e3:7.1f} {t / trip:6.2f} {ff / 1e3:8.0f} {R / 1e3:8.0f} "
                    f"{ft / 1e3:6.0f} {S:7.3f} {v:7.2f}")
            m = nearest(model, t)
            if m is not None and abs(m[0] - t) < 2e-3:
                line += f" | {m[1]:6.3f} {m[2]:5.2f} {m[3] / 1e3:7.0f} {m[4] / 1e3:6.0f}"
            print(line)
    # The cushion's flight by the base force: from F_t (over static) back to 0 after its peak,
    # to F_t above 0 again (the cushion airborne: the base carries less than its weight)
    ip = max(range(len(wave)), key=lambda k: wave[k][2])
    up = next((k for k in range(ip, len(wave)) if wave[k][2] <= 0.0), None)
    if up is not None:
        down = next((k for k in range(up, len(wave)) if wave[k][2] > 0.0), None)
        t_up, v_up = wave[up][0], wave[up][4]
        line = (f"  base force back to static at {t_up * 1e3:.0f} ms, "
                f"{(t_up - wave[ip][0]) / trip:.1f} round trips after its peak "
                f"({wave[ip][0] * 1e3:.0f} ms); block v {v_up:.2f} m/s")
        if down is not None:
            seg = wave[up:down]
            mean_ff = sum(r[1] for r in seg) / len(seg)
            line += (f"; above static again at {wave[down][0] * 1e3:.0f} ms "
                     f"({(wave[down][0] - t_up) / trip:.1f} round trips), mean F_f between "
                     f"{mean_ff / (M * G):.2f} M g, S {wave[up][3]:.3f} -> {wave[down][3]:.3f} m")
        print(line)
    deepest = max(wave, key=lambda r: r[3])
    if phase_fall:
        fall_start, fall_end = phase_fall[0], phase_fall[-1]
        print(f"  falling at about g (R < 0.1 M g, v > 0): {len(phase_fall)} samples between "
              f"{fall_start * 1e3:.0f} and {fall_end * 1e3:.0f} ms "
              f"({fall_start / trip:.1f}-{fall_end / trip:.1f} round trips)")
    else:
        print("  never falls at about g")
    if phase_dec:
        print(f"  decelerating (R > M g): {phase_dec[0] * 1e3:.0f} to {phase_dec[-1] * 1e3:.0f} ms")
    print(f"  deepest S {deepest[3]:.3f} m ({deepest[3] / T:.2f} T) at {deepest[0] * 1e3:.0f} ms"
          + (f"; model's deepest {max(r[1] for r in model):.3f} m" if model else ""))


def turned(scenes, waves):
    """Every scene: the block's velocity when the base force is back to static after its peak
    (the layer unloaded): only a block still moving down then can find the cushion airborne."""
    for i, wave in waves.items():
        ip = max(range(len(wave)), key=lambda k: wave[k][2])
        up = next((k for k in range(ip, len(wave)) if wave[k][2] <= 0.0), None)
        if up is None:
            print(f"  {i:30s} base force not back to static in the run")
        else:
            print(f"  {i:30s} at {wave[up][0] * 1e3:6.1f} ms: v {wave[up][4]:+5.2f} m/s")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ids", nargs="*", help="scene ids (default: M >= 5 t at 10 m/s)")
    ap.add_argument("--model", help="bench/finite_cushion_fit binary: add the model's samples")
    ap.add_argument("--every", type=int, default=8, help="print every n-th DEM sample")
    ap.add_argument("--turned", action="store_true",
                    help="every scene: the block's v when the base force is back to static")
    ap.add_argument("--bounce", action="store_true",
                    help="every scene: the cushion's momentum at its bounce (and the model's)")
    args = ap.parse_args()
    scenes = read_scenes(os.path.join(ROOT, "data/slab3d/scenes.csv"))
    waves = read_waveforms(os.path.join(ROOT, "docs/slab3d/waveforms.csv"))
    if args.turned:
        turned(scenes, waves)
        return
    if args.bounce:
        bounce(scenes, waves, args.model)
        return
    ids = args.ids or [i for i, s in scenes.items()
                       if float(s["M_kg"]) >= 5000 and abs(float(s["v0_m_s"]) - 10.0) < 0.01]
    for i in ids:
        if i not in scenes or i not in waves:
            sys.exit(f"heavy_resistance.py: no scene or waveform '{i}'")
        model = model_dump(args.model, i) if args.model else []
        analyse(scenes[i], waves[i], model, args.every)


if __name__ == "__main__":
    main()
