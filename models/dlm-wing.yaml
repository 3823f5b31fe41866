kind: modal
name: dlm-wing
description: >
  A rigid rectangular wing on heave and pitch springs (a three-dimensional typical section): half span 3 m,
  chord 1 m, elastic axis at 35 % chord, centre of gravity at 45 % chord, 60 kg/m, radius of gyration 25 % chord
  about the centre of gravity; heave 12 rad/s, pitch about 30 rad/s uncoupled. Doublet-lattice aerodynamics
  (Albano & Rodden 1969) on 8 x 4 boxes with the mirror image, a beam spline through two grids on the elastic
  axis. An example of the `aero: kind: dlm` keys (docs/user-guide.md "Doublet-lattice aerodynamics"); `whirl aero` writes
  its Q(k), boxes and pressures, scripts/plot_aero.py plots them.
units: SI
structure:
  n_modes: 2
  mode_names: heave, pitch
  # q1 = heave (+z, m), q2 = pitch nose up (rad) about the elastic axis; the CG 0.1 m aft: M12 = -m d
  mass: [[180.0, -18.0], [-18.0, 13.05]]
  stiffness: [[25920.0, 0.0], [0.0, 11745.0]]
aero:
  kind: dlm
  ref_length: 0.5          # semichord b of k = omega b / V
  mach: 0.0
  k_list: [0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.25, 1.5, 1.75, 2.0]
  symmetry: symmetric
  surfaces:
    - name: wing
      root_le: [0, 0, 0]
      tip_le: [0, 3, 0]
      root_chord: 1.0
      tip_chord: 1.0
      n_span: 8
      n_chord: 4
  splines:
    - name: elastic axis
      kind: beam
      surface: wing
      grids: [1, 2]
  # grid id, x, y, z (aerodynamic frame: x downstream, z up)
  grids: [[1, 0.35, 0.0, 0.0], [2, 0.35, 3.0, 0.0]]
  # 6 rows per grid (T1 T2 T3 R1 R2 R3), columns heave, pitch
  grid_modes: [[0, 0], [0, 0], [1, 0], [0, 0], [0, 1], [0, 0],
               [0, 0], [0, 0], [1, 0], [0, 0], [0, 1], [0, 0]]
flutter:
  v_min: 10
  v_max: 150
  n_speeds: 71
  method: g
