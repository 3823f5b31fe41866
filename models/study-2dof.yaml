# The thesis' 2-DOF whirl-flutter study (chapter 3): windmilling trim, V = 0.2 .. 1.4 V_D,
# Houbolt-Reed reference, TM with rigid blades, TM with elastic (modal, 3 modes) blades for k_scale 10, 2,
# 1, 0.5, 0.25, and the mass/stiffness study of thesis §3.3.2 (k 2 / m 1 = the k 2 case, k 1 / m 0.5,
# k 2 / m 2). Every TM set gets the propeller mass removed and I_p,add = 3.093 kg m^2 (the structure file's
# attachment) as a gyroscopic matrix. The thesis values of Table 3.4 stand beside ours in the report; its
# propeller geometry differs from ours (the thesis gives no planform), so orderings and rough ratios should agree, numbers not.
#   whirl run models/study-2dof.yaml --out run-2dof        (whole study)
#   whirl run --quick                                      (CI: 4 speeds, 2 TM sets, coarse map)
#   whirl sweep models/study-2dof.yaml --out tms           (only the TM sets)
kind: study
name: study-2dof
description: >-
  Thesis chapter 3: 2-DOF pylon (Table 3.1) with the reference propeller, windmilling, HR vs TM (rigid and
  elastic blades), blade stiffness and mass scaling, whirl stability maps.
propeller_file: propeller.yaml
structure_file: 2dof.yaml
trim: windmill
speeds: {from: 0.2, to: 1.4, step: 0.05}      # x V_D: 25 speeds (thesis §3.1.3)
pulse: {shape: raised_cosine, f_max: 30, amplitude: 5.0e-4, samples_per_width: 50, record_widths: 50}
# accuracy 1e-4: the identification's default (free steps; TM within 5e-6 of the old 1e-6 capped steps, docs/developer-guide.md "Performance")
simulation: {accuracy: 1.0e-4, n_modes: 3, unsteady_lift: false, linearity: one}
cases:
  - {name: tm_rigid, label: "TM rigid", blades: rigid, thesis: 146.79, quick: true}
  - {name: tm_k10, label: "TM k 10", blades: modal, k_scale: 10, thesis: 167.66}
  - {name: tm_k2, label: "TM k 2 (m 1)", blades: modal, k_scale: 2, thesis_stable: true}
  - {name: tm_k1, label: "TM k 1", blades: modal, k_scale: 1, thesis_stable: true, quick: true}
  - {name: tm_k05, label: "TM k 0.5", blades: modal, k_scale: 0.5, thesis: 192.71}
  - {name: tm_k025, label: "TM k 0.25", blades: modal, k_scale: 0.25, thesis: 70.88}
  - {name: tm_k1_m05, label: "TM k 1 / m 0.5", blades: modal, k_scale: 1, m_scale: 0.5}
  - {name: tm_k2_m2, label: "TM k 2 / m 2", blades: modal, k_scale: 2, m_scale: 2}
  - {name: tm_rigid_cd0015, label: "TM rigid, C_D,min 0.015", blades: rigid, cd_min: 0.015}
  # the same blades with Jones-Wagner lift lag per strip: the thesis' Simpack strips are "unsteady strip theory"
  # (thesis §3.1.1) without the model named; the report's table "Strip aerodynamics" says which comes nearer
  - {name: tm_rigid_wagner, label: "TM rigid, Wagner lift lag", blades: rigid, unsteady_lift: true, thesis: 146.79}
  - {name: tm_k10_wagner, label: "TM k 10, Wagner lift lag", blades: modal, k_scale: 10, unsteady_lift: true, thesis: 167.66}
  - {name: tm_k2_wagner, label: "TM k 2, Wagner lift lag", blades: modal, k_scale: 2, unsteady_lift: true, thesis_stable: true}
  - {name: tm_k1_wagner, label: "TM k 1, Wagner lift lag", blades: modal, k_scale: 1, unsteady_lift: true, thesis_stable: true}
  - {name: tm_k05_wagner, label: "TM k 0.5, Wagner lift lag", blades: modal, k_scale: 0.5, unsteady_lift: true, thesis: 192.71}
  - {name: tm_k025_wagner, label: "TM k 0.25, Wagner lift lag", blades: modal, k_scale: 0.25, unsteady_lift: true, thesis: 70.88}
# steady_loads: the generalised force of the trim's steady shaft torque on the pylon's gimbal axes, which
# the hub-fixed TM loads leave out (docs/steady-loads.md; zero at windmilling); none = the thesis' method
flutter: {method: g, hr: true, thesis_hr: 138.22, v_min: 28.4, v_max: 198.8, n_speeds: 121, steady_loads: gimbal_pitch_yaw}
maps:
  grid: "omega_theta=40:100:13,omega_psi=40:100:13"   # rad/s; the pylon: 62.73, 69.05
  at:
    - {case: hr, v: [142]}
    - {case: tm_rigid, v: [142], quick: true}
    - {case: tm_k1, v: [142]}                            # thesis Fig. 3.7 at V_D: nominal,
    - {case: tm_k1_m05, v: [142]}                        #   lighter blades (m 0.5),
    - {case: tm_k2, v: [142]}                            #   stiffer blades (k 2),
    - {case: tm_k2_m2, v: [142]}                         #   both scaled (k 2 / m 2)
    - {case: tm_k025, v: [71, 99.4, 142]}                # thesis Fig. 3.9: k 0.25 at 0.5, 0.7, 1.0 V_D
validate: {speeds: [110, 120, 125, 130, 140], blades: rigid, t_end: 3.0}   # whirl validate (thesis Fig. 2.7)
quick: {speeds: [0.2, 0.6, 1.0, 1.4], record_widths: 20, samples_per_width: 40, n_speeds: 61,
        map_grid: "omega_theta=40:100:5,omega_psi=40:100:5"}
