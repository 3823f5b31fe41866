# 2-DOF whirl-flutter pylon (thesis Table 3.1, Fig. 3.1).
#
# A rigid shaft pivots at a = 0.85 m behind the hub in pitch theta and yaw psi; the hub moves by
# z = -a theta, y = +a psi in frame P (x along the propeller axis in flight direction), so
# Phi_hub = [theta: (0, 0, -a, 0, 1, 0), psi: (0, a, 0, 0, 0, 1)].
# K_theta = 1.37e5 N m/rad, K_psi = 1.66e5 N m/rad, I_theta = I_psi = 34.82 kg m^2 about the pivot (the
# structure carries the propeller mass): omega_theta = 62.73 rad/s, omega_psi = 69.05 rad/s.
# Propeller: Houbolt-Reed strip theory over the blade of models/propeller.yaml (lift slope of its aero
# block, Theodorsen lift deficiency at 1/rev, no finite-blade correction), with the gyroscopic matrix of
# the modelled rotating inertia (the blades, ~3.6 kg m^2) plus I_p,add = 3.093 kg m^2, total ~6.69 kg m^2.
# Speeds 0.2 V_D ... 1.4 V_D with V_D = 142 m/s; sea level rho = 1.255 kg/m^3.
kind: modal
name: 2dof-pylon
description: >-
  Thesis Table 3.1 pylon (pitch/yaw about a pivot 0.85 m behind the hub) with the reference propeller as a
  Houbolt-Reed propeller and the additional rotating inertia I_p,add = 3.093 kg m^2.
units: SI
structure:
  n_modes: 2
  mode_names: "theta, psi"
  mass:
    - [34.82, 0.0]
    - [0.0, 34.82]
  stiffness:
    - [1.37e5, 0.0]
    - [0.0, 1.66e5]
propellers:
  - name: propeller
    model: hr
    propeller_file: propeller.yaml
    lift_lag: at_075R     # Theodorsen C(k) at 1/rev, one at 0.75 R (classical HR, docs/user-guide.md "Houbolt-Reed")
    rotor_inertia: true
    added_polar_inertia: 3.093
    hub_modes:          # columns: theta, psi
      - [0.0, 0.0]      # x
      - [0.0, 0.85]     # y
      - [-0.85, 0.0]    # z
      - [0.0, 0.0]      # phi
      - [1.0, 0.0]      # theta
      - [0.0, 1.0]      # psi
flutter:
  rho: 1.255
  v_min: 28.4           # 0.2 V_D
  v_max: 198.8          # 1.4 V_D
  n_speeds: 121
  method: g
