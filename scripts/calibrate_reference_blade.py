#!/usr/bin/python3
"""Two-target calibration of the reference blade's planform (docs/calibration.md).

    /usr/bin/python3 scripts/calibrate_reference_blade.py eval  R_ROOT ROOT_CHORD ROOT_TWIST [J_TWIST [TIP_CHORD]]
    /usr/bin/python3 scripts/calibrate_reference_blade.py solve KEY1,KEY2 R_ROOT ROOT_CHORD ROOT_TWIST J_TWIST [TIP_CHORD]
    /usr/bin/python3 scripts/calibrate_reference_blade.py write R_ROOT ROOT_CHORD ROOT_TWIST J_TWIST [TIP_CHORD] > propeller.yaml

(J_TWIST 0: linear twist. The reference blade: write 0.28 2.0 56 0; `write` prints models/propeller.yaml with
the candidate's stations.) WHIRL (environment) names the whirl program, default build/app/whirl.

Targets (thesis Table 3.4, 2-DOF pylon, windmilling, backward whirl): the Houbolt-Reed flutter speed
138.22 m/s (models/2dof.yaml, its lift lag) and the rigid-blade TM flutter speed 146.79 m/s (quasi-steady
strips, the study's settings), each within 2 %.

A candidate planform (scripts/design_reference_blade.py: root radius, root-chord factor, root twist with
zero twist at 0.75 R, J of the ideal-twist shape, tip-chord factor) gets its section data from that
script: rho_eff and the density slope rho_slope for blade mass 1.542 kg and all-blade polar inertia
3.597 kg m^2 (thesis Table 3.2), then the modulus E for the first bending mode at FLAP_HZ at Omega (secant on
omega^2(E) with `whirl modes`). The candidate's propeller file (models/propeller.yaml with the new stations)
goes into a fresh folder under /tmp/calib (environment CALIB_TMP) with a copy of models/2dof.yaml and a one-case study (rigid blades,
windmilling, the speeds 0.7 ... 1.3 V_D of models/study-2dof.yaml, its pulse and simulation settings), run
by `whirl run --no-plots --json`: that gives the HR and the rigid-TM flutter speed in one go (~15 s).
Every evaluation is appended as one JSON line to /tmp/calib/log.jsonl. models/ is only
read. `solve` starts from the given planform and finds the two named keys (e.g. r_root,root_twist) by
Newton steps on the two targets with a finite-difference Jacobian. Exit codes: 0 ok, 2 bad input, 1 other errors.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import design_reference_blade as dsg  # noqa: E402

PROG = "calibrate_reference_blade.py"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WHIRL = os.environ.get("WHIRL", os.path.join(REPO, "build", "app", "whirl"))
TMP = os.environ.get("CALIB_TMP", "/tmp/calib")
LOG = os.path.join(TMP, "log.jsonl")
HR_TARGET = 138.22      # m/s, thesis Table 3.4
TM_TARGET = 146.79      # m/s, thesis Table 3.4
FLAP_HZ = 40.7          # Hz, first flap at Omega, ~1.5P (thesis §2.3.3, as the first design)
OMEGA = 168.3
TRIM_V = [99.4, 142.0, 184.6]  # m/s (0.7, 1.0, 1.3 V_D): where max |C_L| of the windmilling trim is reported

STUDY = """kind: study
name: calib-rigid
description: HR and rigid-blade TM flutter speeds of a candidate planform (scripts/calibrate_reference_blade.py)
propeller_file: propeller.yaml
structure_file: 2dof.yaml
trim: windmill
speeds: {from: 0.7, to: 1.3, step: 0.05}
pulse: {shape: raised_cosine, f_max: 30, amplitude: 5.0e-4, samples_per_width: 50, record_widths: 50}
simulation: {accuracy: 1.0e-6, n_modes: 3, unsteady_lift: false, linearity: none}
cases:
  - {name: tm_rigid, label: "TM rigid", blades: rigid, thesis: 146.79}
flutter: {method: g, hr: true, thesis_hr: 138.22, v_min: 99.4, v_max: 184.6, n_speeds: 61, steady_loads: gimbal_pitch_yaw}
"""


def whirl(args, cwd):
    p = subprocess.run([WHIRL] + args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"whirl {' '.join(args)} (in {cwd}) failed (exit {p.returncode}):\n{p.stderr[-2000:]}")
    return json.loads(p.stdout)


def propeller_text(rows, header):
    with open(os.path.join(REPO, "models", "propeller.yaml")) as f:
        text = f.read()
    lines = [ln for ln in text.splitlines() if not ln.startswith("    - {r:")]
    i = next(k for k, ln in enumerate(lines) if ln.strip() == "stations:")
    body = lines[:i + 1] + dsg.station_lines(rows) + lines[i + 1:]
    if header is not None:
        j = next(k for k, ln in enumerate(body) if ln.startswith("kind:"))
        body = header + body[j:]
    return "\n".join(body) + "\n"


def flap1(d, rows):
    with open(os.path.join(d, "propeller.yaml"), "w") as f:
        f.write(propeller_text(rows, []))
    modes = whirl(["modes", "propeller.yaml", "--modes", "3", "--json"], d)["campbell"][0]["modes"]
    m = modes[0]  # the fundamental (flatwise) bending mode; with a large twist it may count as lag
    return m["freq_hz"], f"{m['kind']} (flap energy {m['energy']['flap']:.2f})"


def design(pl):
    """Section data for planform pl: (rows, E, rho, rho_slope, mode-1 Hz and kind)."""
    d = tempfile.mkdtemp(prefix="modes.", dir=TMP)
    try:
        rho, tc = dsg.solve_rho_tc(pl)
        E1, E2 = 15e9, 25e9
        f1, _ = flap1(d, dsg.stations(pl, E1, rho, tc))
        f2, _ = flap1(d, dsg.stations(pl, E2, rho, tc))
        for _ in range(8):  # secant on omega^2(E) (linear but for the mode shape's change)
            w1, w2, wt = (2 * math.pi * f1) ** 2, (2 * math.pi * f2) ** 2, (2 * math.pi * FLAP_HZ) ** 2
            E = max(0.5 * E2, min(2.0 * E2, E2 + (wt - w2) * (E2 - E1) / (w2 - w1)))
            rows = dsg.stations(pl, E, rho, tc)
            f, kind = flap1(d, rows)
            if abs(f - FLAP_HZ) < 0.002:
                break
            E1, f1, E2, f2 = E2, f2, E, f
        if abs(f - FLAP_HZ) > 0.01:
            raise RuntimeError(f"first mode {f:.3f} Hz {kind}, wanted {FLAP_HZ} Hz")
        return rows, E, rho, tc, f, kind
    finally:
        shutil.rmtree(d, ignore_errors=True)


def evaluate(pl, keep=False):
    os.makedirs(TMP, exist_ok=True)
    rows, E, rho, tc, f, kind = design(pl)
    d = tempfile.mkdtemp(prefix="cand.", dir=TMP)
    try:
        with open(os.path.join(d, "propeller.yaml"), "w") as fp:
            fp.write(propeller_text(rows, []))
        shutil.copy(os.path.join(REPO, "models", "2dof.yaml"), d)
        with open(os.path.join(d, "study.yaml"), "w") as fp:
            fp.write(STUDY)
        desc = whirl(["describe", "propeller.yaml", "--json"], d)
        res = whirl(["run", "study.yaml", "--out", "run", "--no-plots", "--json"], d)
        fs = res["flutter_speeds"]
        vs = TRIM_V + ([fs["tm_rigid"]] if fs.get("tm_rigid") else [])
        trim = whirl(["trim", "propeller.yaml", "--trim", "windmill", "--blades", "rigid", "--json",
                      "--v", ",".join(f"{v:.3f}" for v in vs)], d)
        stall = {f"{p['v_m_s']:.1f}": round(p["max_abs_cl"], 4) for p in trim["points"]}
        entry = dict(planform=pl, E_GPa=E / 1e9, rho_eff=rho, rho_slope=tc, mode1_hz=f, mode1_kind=kind,
                     blade_mass_kg=desc["blade"]["mass_kg"],
                     polar_all_kg_m2=desc["propeller"]["blades_polar_inertia_kg_m2"],
                     transverse_all_kg_m2=desc["propeller"]["blades_transverse_inertia_kg_m2"],
                     activity_factor=activity_factor(rows), max_abs_cl_windmill=stall, hr_m_s=fs.get("hr"), tm_rigid_m_s=fs.get("tm_rigid"))
        for k, t in (("hr_m_s", HR_TARGET), ("tm_rigid_m_s", TM_TARGET)):
            entry[k.replace("_m_s", "_vs_thesis_pct")] = None if entry[k] is None else 100 * (entry[k] / t - 1)
        with open(LOG, "a") as fp:
            fp.write(json.dumps(entry) + "\n")
        print(f"{pl} -> HR {entry['hr_m_s']}, TM rigid {entry['tm_rigid_m_s']} "
              f"max|CL| {stall} (E {E / 1e9:.3f} GPa, rho {rho:.1f}, rho_slope {tc:.3f}, AF {entry['activity_factor']:.1f})",
              file=sys.stderr, flush=True)
        return entry
    finally:
        if not keep:
            shutil.rmtree(d, ignore_errors=True)


def activity_factor(rows):
    """AF = (1e5/16) int (c/D) x^3 dx from x = max(x_root, 0.15) to 1, chord linear between stations."""
    D = 2 * dsg.R
    af = 0.0
    for a, b in zip(rows[:-1], rows[1:]):
        n = 100
        for k in range(n):
            w = (k + 0.5) / n
            x = (a["r"] + w * (b["r"] - a["r"])) / dsg.R
            if x < 0.15:
                continue
            c = a["chord"] + w * (b["chord"] - a["chord"])
            af += c / D * x**3 * (b["r"] - a["r"]) / dsg.R / n
    return 1e5 / 16 * af


def residual(e):
    return [math.log(e["hr_m_s"] / HR_TARGET), math.log(e["tm_rigid_m_s"] / TM_TARGET)]


STEPS = {"r_root": 0.01, "root_chord": 0.1, "root_twist": 2.0, "j_twist": 1.0, "tip_chord": 0.1}


def solve(pl0, unknowns, steps=5):
    """Newton steps on the two targets (log of the flutter-speed ratios) for two planform keys."""
    pl = dict(pl0)
    for it in range(steps):
        e0 = evaluate(pl)
        f0 = residual(e0)
        if max(abs(v) for v in f0) < 0.002:
            return e0
        J = [[0.0, 0.0], [0.0, 0.0]]
        for j, k in enumerate(unknowns):
            pj = dict(pl)
            pj[k] += STEPS[k]
            fj = residual(evaluate(pj))
            for i in range(2):
                J[i][j] = (fj[i] - f0[i]) / STEPS[k]
        det = J[0][0] * J[1][1] - J[0][1] * J[1][0]
        dx = [-(J[1][1] * f0[0] - J[0][1] * f0[1]) / det, -(-J[1][0] * f0[0] + J[0][0] * f0[1]) / det]
        for j, k in enumerate(unknowns):
            pl[k] += dx[j]
        print(f"newton step {it}: {pl}", file=sys.stderr, flush=True)
    return evaluate(pl)


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("eval", "solve", "write"):
        print(__doc__, file=sys.stderr)
        return 2
    if not os.path.isfile(WHIRL):
        print(f"{PROG}: no whirl program at {WHIRL} (build first or set WHIRL)", file=sys.stderr)
        return 2
    try:
        a = [float(v) for v in sys.argv[2:] if sys.argv[1] != "solve"]
    except ValueError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    os.makedirs(TMP, exist_ok=True)
    try:
        if sys.argv[1] == "eval":
            pl = dict(r_root=a[0], root_chord=a[1], root_twist=a[2], j_twist=a[3] if len(a) > 3 else 1.5,
                      tip_chord=a[4] if len(a) > 4 else 1.0)
            print(json.dumps(evaluate(pl)))
        elif sys.argv[1] == "solve":
            unknowns = sys.argv[2].split(",")
            a = [float(v) for v in sys.argv[3:]]
            pl = dict(r_root=a[0], root_chord=a[1], root_twist=a[2], j_twist=a[3], tip_chord=a[4] if len(a) > 4 else 1.0)
            if len(unknowns) != 2 or any(k not in STEPS for k in unknowns):
                print(f"{PROG}: solve needs two of {', '.join(STEPS)} (got {sys.argv[2]})", file=sys.stderr)
                return 2
            print(json.dumps(solve(pl, unknowns)))
        else:
            pl = dict(r_root=a[0], root_chord=a[1], root_twist=a[2], j_twist=a[3], tip_chord=a[4] if len(a) > 4 else 1.0)
            rows, E, rho, tc, f, kind = design(pl)
            print(f"# E {E / 1e9:.4f} GPa, rho_eff {rho:.4f} kg/m^3, rho_slope {tc:.4f}, mode 1 {f:.3f} Hz {kind}",
                  file=sys.stderr)
            print(propeller_text(rows, None), end="")
    except (RuntimeError, ValueError, KeyError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
