#!/usr/bin/env python3
"""How the reference blade of models/propeller.yaml is made (a record of the design, not a build step).

Planform (a turboprop-like blade, D = 2.5 m), given by five numbers (PLANFORM below):
  * root (spinner) radius r_root; the stations keep their radii from 0.5 R outboard and are remapped
    linearly between r_root and 0.5 R inboard;
  * root-chord factor: the shank chord 0.12 m times this factor, blended linearly into the unchanged
    chord at 0.5 R (maximum chord 0.19 m at 0.5 R, 0.095 m at the tip);
  * root twist: twist(eta) = twist_root * s(eta) / s(eta_root), s(eta) = atan(J/(pi eta)) - atan(J/(0.75 pi))
    (the shape of the ideal twist for the advance ratio J, zero at 0.75 R, the blade angle's reference);
  * J of that twist shape (0: linear twist, the limit of a large J);
  * tip-chord factor: the tip chord 0.095 m times this factor, blended linearly into the chord at 0.5 R.
Section model: foam-cored composite airfoil section, area A = kA c t, flatwise area moment I_f = kf c t^3,
edgewise I_e = ke t c^3, St-Venant torsion J = kJ c t^3 (NACA-4-digit-like shape factors). The thickness
ratio is t/c = TC_SHAPE (0.28 at the root to 0.065 at the tip). The effective density is rho_eff (1 +
rho_slope s), s = 0 at the root and 1 at the tip (a foam-cored composite blade whose inboard sections hold
more foam), and the modulus scales alike, E (1 + rho_slope s) (uniform specific stiffness); rho_eff and
rho_slope are solved so that blade mass 1.542 kg and all-blade polar inertia 3.597 kg m^2 (thesis Table 3.2) hold; the
modulus E sets the first bending frequency 1.5P at Omega at the nominal pitch (thesis §2.3.3; found with
`whirl modes` by scripts/calibrate_reference_blade.py).

Usage: design_reference_blade.py [--two-target] [E_GPa [RHO RHO_SLOPE]] -> prints the station lines of the
YAML (without RHO and RHO_SLOPE they are solved for the thesis' mass and polar inertia). Import: stations(...).
The reference blade (models/propeller.yaml): design_reference_blade.py 20.25 685 0 (PLANFORM_REFERENCE, uniform
density); the two-target blade (models/examples/propeller-two-target.yaml, docs/calibration.md):
design_reference_blade.py --two-target with E from its header.
"""
import math
import sys

R = 1.25                      # m, tip radius (D = 2.5 m, thesis Table 3.2)
N_BLADES = 5
BLADE_MASS = 1.542            # kg (thesis Table 3.2)
POLAR_ALL = 3.597             # kg m^2, all blades (thesis Table 3.2)
ETA_BASE = [0.20, 0.25, 0.30, 0.40, 0.50, 0.60, 0.70, 0.75, 0.80, 0.90, 0.95, 1.00]
CHORD_BASE = [0.120, 0.150, 0.170, 0.188, 0.190, 0.184, 0.172, 0.165, 0.156, 0.134, 0.118, 0.095]
TC_SHAPE = [0.28, 0.20, 0.17, 0.14, 0.12, 0.105, 0.095, 0.090, 0.085, 0.075, 0.070, 0.065]
ETA_FIXED = 0.5               # stations from here outboard keep their radius
kA, kf, ke, kJ = 0.685, 0.037, 0.036, 0.155
G_OVER_E = 0.25               # laminate with +-45 deg plies (torsion); 0.10 made the blade diverge in torsion
KSHEAR = 5.0 / 6.0
NOMINAL_PITCH = 40.0          # deg at 0.75 R (propeller.nominal_pitch_075)
# the calibrated planform (docs/calibration.md) and the first design (models/propeller.yaml before the calibration)
# models/propeller.yaml, the reference blade: E 20.25 GPa, uniform density 685 kg/m^3 (RHO_SLOPE 0)
PLANFORM_REFERENCE = dict(r_root=0.25, root_chord=1.0, root_twist=27.832, j_twist=1.5, tip_chord=1.0)
# models/examples/propeller-two-target.yaml (docs/calibration.md): both thesis 2-DOF speeds, stalled strips
PLANFORM_TWO_TARGET = dict(r_root=0.28, root_chord=2.0, root_twist=56.0, j_twist=0.0, tip_chord=1.0)
PLANFORM = PLANFORM_REFERENCE
FIRST_DESIGN = dict(r_root=0.25, root_chord=1.0, root_twist=27.832, j_twist=1.5, tip_chord=1.0)  # E 20.25 GPa, rho 685, slope 0


def geometry(r_root, root_chord, root_twist, j_twist, tip_chord=1.0):
    """Radii (m), chords (m) and twists (deg) of the stations for a planform."""
    e_root = r_root / R
    eta = []
    for e in ETA_BASE:
        if e >= ETA_FIXED:
            eta.append(e)
        else:
            eta.append(ETA_FIXED - (ETA_FIXED - e) * (ETA_FIXED - e_root) / (ETA_FIXED - ETA_BASE[0]))
    chord = []
    for i, c in enumerate(CHORD_BASE):
        w = max(0.0, (ETA_FIXED - eta[i]) / (ETA_FIXED - e_root))
        wt = max(0.0, (eta[i] - ETA_FIXED) / (1.0 - ETA_FIXED))
        chord.append(c * (1.0 + (root_chord - 1.0) * w + (tip_chord - 1.0) * wt))

    def shape(e):  # j_twist 0: linear twist (the limit J -> infinity)
        if j_twist == 0:
            return 0.75 - e
        return math.atan(j_twist / (math.pi * e)) - math.atan(j_twist / (math.pi * 0.75))
    twist = [root_twist * shape(e) / shape(e_root) for e in eta]
    return [e * R for e in eta], chord, twist


def stations(planform, E, rho, rho_slope):
    r, chord, twist = geometry(**planform)
    e_root = r[0] / R
    tc = TC_SHAPE
    rows = []
    for i in range(len(r)):
        c, t = chord[i], chord[i] * tc[i]
        # effective density rho (1 + rho_slope s), s = 0 at the root, 1 at the tip: rho_slope > 0 is a
        # lighter (more foam-cored) inboard blade and moves mass outboard
        # the laminate fraction sets modulus and density alike (uniform specific stiffness E/rho)
        f_i = 1.0 + rho_slope * (r[i] - r[0]) / (R - r[0])
        rho_i, E_i = rho * f_i, E * f_i
        A, If, Ie, J = kA * c * t, kf * c * t**3, ke * t * c**3, kJ * c * t**3
        rows.append(dict(r=r[i], chord=c, twist=twist[i], thickness=tc[i], EA=E_i * A, EI_flap=E_i * If, EI_lag=E_i * Ie,
                         GJ=G_OVER_E * E_i * J, GA_flap=KSHEAR * G_OVER_E * E_i * A, GA_lag=KSHEAR * G_OVER_E * E_i * A,
                         mass=rho_i * A, i_flap=rho_i * If, i_lag=rho_i * Ie))
    return rows


def mass_inertia(rows, pitch_075=NOMINAL_PITCH):
    """Blade mass (kg) and one blade's polar inertia (kg m^2) at the blade angle pitch_075 (deg), section data
    linear between stations (`whirl describe` gives the model's own numbers)."""
    mass = inertia = 0.0
    for a, b in zip(rows[:-1], rows[1:]):
        n = 200
        dr = (b["r"] - a["r"]) / n
        for k in range(n):
            w = (k + 0.5) / n
            r = a["r"] + w * (b["r"] - a["r"])
            m = a["mass"] + w * (b["mass"] - a["mass"])
            th = math.radians(pitch_075 + a["twist"] + w * (b["twist"] - a["twist"]))
            il = (a["i_lag"] + w * (b["i_lag"] - a["i_lag"])) * math.cos(th) ** 2 \
                + (a["i_flap"] + w * (b["i_flap"] - a["i_flap"])) * math.sin(th) ** 2
            mass += m * dr
            inertia += (m * r * r + il) * dr
    return mass, inertia


def solve_rho_tc(planform, E=20e9):
    """rho_eff (at the root) and rho_slope for the thesis' blade mass and polar inertia (bisection on rho_slope,
    rho by scaling)."""
    def rho_for(g):
        m, _ = mass_inertia(stations(planform, E, 1.0, g))
        return BLADE_MASS / m

    def err(g):
        _, ip = mass_inertia(stations(planform, E, rho_for(g), g))
        return N_BLADES * ip - POLAR_ALL
    lo, hi = -0.6, 3.0
    if err(lo) * err(hi) > 0:
        raise ValueError(f"no rho_slope in [{lo}, {hi}] gives the polar inertia for planform {planform}")
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if err(lo) * err(mid) <= 0:
            hi = mid
        else:
            lo = mid
    g = 0.5 * (lo + hi)
    return rho_for(g), g


def station_lines(rows):
    return ["    - {" + ", ".join(f"{k}: {v:.5g}" for k, v in s.items()) + ", pitch_axis: 0.30}" for s in rows]


def main():
    args = sys.argv[1:]
    planform = PLANFORM
    if args and args[0] == "--two-target":
        planform, args = PLANFORM_TWO_TARGET, args[1:]
    E = float(args[0]) * 1e9 if args else 20e9
    if len(args) > 2:
        rho, g = float(args[1]), float(args[2])
    else:
        rho, g = solve_rho_tc(planform, E)
    rows = stations(planform, E, rho, g)
    m, ip = mass_inertia(rows)
    print(f"# rho_eff {rho:.5g} kg/m^3 at the root, rho_slope {g:.4f}: blade mass {m:.4f} kg, polar inertia one blade "
          f"{ip:.4f} kg m^2 (x5 = {5 * ip:.4f})", file=sys.stderr)
    print("\n".join(station_lines(rows)))


if __name__ == "__main__":
    main()
