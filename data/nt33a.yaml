# NT-33A (Cornell variable-stability T-33), the eight flight conditions of
# CR-2144, bare airframe.  The top level is flight condition 1: sea level,
# M 0.204, power approach (230 gal tip tanks, 25 % internal fuel, full flaps,
# gear down, 1.4 Vs), 11,800 lb, cg 26.0 % MAC, in the non-dimensional form of
# Table II-1; conditions: below adds the same condition in the dimensional form
# of Tables II-3/II-7 (fc1-dimensional) and conditions 2 to 8 (clean, sea level
# to 40,000 ft, M 0.24 to 0.75), which CR-2144 gives in that form only.
#
# Source: R. K. Heffley and W. F. Jewell, "Aircraft Handling Qualities Data",
# NASA CR-2144 (Systems Technology, Inc., December 1972; NTRS 19730003312;
# "Distribution Statement: Unclassified - Unlimited").  Section II, NT-33A:
#   Table II-1 (report p. 21)  non-dimensional stability-axis derivatives
#   Table II-2 (report p. 22)  flight condition, mass, inertias (body axes)
#   Table II-3 (p. 23), II-7 (p. 27)  dimensional derivatives, body axes
#        (conditions: below; docs/nt33a-data.md compares them with Table II-1)
#   Table II-4 (p. 24), II-8 (p. 28)  the published modes (transfer-function
#        denominators), tests/data/nt33a-published.csv
# The numbers were taken from the page-by-page transcription of CR-2144 in
# celikgo/galata, tests/validation/reference/nt33a_fc1.csv (each value with
# its table and page; read from the page images, the scan's text layer is
# unusable); conditions 2 to 8 from a second, complete transcription
# (weijiansh1/pingmo, six_channel_model_2026-10-29/literature/cr2144_*.csv),
# which agrees with the first on condition 1 and drops trailing zeros: they
# are restored to the three significant figures CR-2144 prints.  What is
# assumed here and not printed is marked ASSUMED.
# Provenance and the checks: docs/nt33a-data.md.  Field meanings:
# docs/data-format.md.
name: NT-33A (NASA CR-2144, eight flight conditions)
units: english               # ft, slug, lb, s, as CR-2144 prints them

handling_qualities:
  # MIL-F-8785C 1.3: Class IV, high-maneuverability airplanes (the T-33 is a
  # jet trainer of that class); 1.8: the power approach (fc1) is a terminal
  # flight phase, Category C, the cruise conditions fc2-fc8 Category B (rate
  # fc1 with --category C).
  class: IV
  category: B

flight_condition:            # Table II-2
  altitude: 0                # ft, sea level
  mach: 0.204
  # Table II-2 prints no density: the 1976 U.S. Standard Atmosphere at sea
  # level, 0.0023769 slug/ft^3 (ASSUMED as standard day); with the printed
  # V it gives 0.5 rho V^2 = 61.78 lb/ft^2 beside the printed Q = 61.7.
  density: 0.0023769         # slug/ft^3
  true_airspeed: 228.0       # ft/s, VTO(FPS)
  dynamic_pressure: 61.7     # lb/ft^2, Q(PSF), checked against 0.5 rho V^2
  gravity: 32.174            # ft/s^2, standard (ASSUMED; CR-2144 Appendix A)

mass:                        # Table II-2
  weight: 11800              # lb, W(LBS); W/(qbar S) = 0.8137 (Table II-1 prints CL 0.813)
  cg_pct_mac: 26.0           # C.G.(MGC) 0.260

geometry:                    # Table II-2 header
  wing_area: 234.8           # ft^2
  span: 37.54                # ft
  mac: 6.72                  # ft

inertia:
  # Table II-2: body axes (CR-2144's fuselage reference line), the trim alpha
  # of 2.2 deg measured from it; principal axis 1.42 deg below (EPSILON -1.42).
  axes: body
  ixx: 12700                 # slug ft^2, IX
  iyy: 20700                 # IY
  izz: 32001                 # IZ
  ixz: 480                   # IXZ

reference_trim:
  alpha_deg: 2.20            # Table II-2, ALPHA(DEG), level flight (GAMMA 0)
  # CR-2144 prints no trim elevator; the linear analyses do not depend on it
  # (the derivatives are constants).  ASSUMED 0.
  delta_e_deg: 0

derivatives:
  # Table II-1, stability axes, per rad; p, r per (p b/2V), (r b/2V); q,
  # alpha-dot per (q c/2V).  CR-2144 gives no speed derivatives for this
  # condition: its body-axis X_u*, Z_u*, M_u* (Table II-3) rotated into the
  # stability axes are -0.0468, -0.2821 and 0.0000 1/s (1/(ft s)), the values
  # of CL_V = CD_V = Cm_V = 0 with thrust constant: so 0 here (the default).
  # CL_q, CL_alphadot: Table II-3 prints Z_q = Z_wdot = 0, so 0.  CY_p, CY_r,
  # CY_da: not printed, CR-2144's lateral equations (Appendix C) omit them: 0.
  CL_alpha: 5.22
  CL_q: 0
  CL_de: 0.34
  CD: 0.135                  # CD at the trim
  CD_alpha: 0.54
  Cm_alpha: -0.401
  Cm_alphadot: -5.0
  Cm_q: -10.0
  Cm_de: -0.89
  CY_beta: -0.72
  CY_dr: 0.17
  Cl_beta: -0.127
  Cl_p: -0.57
  Cl_r: 0.20
  # CR-2144 takes delta_a positive for a right-wing-down rolling moment
  # (Appendix A, p. A-5) and prints Cl_da = 0.14, Cn_da = -0.009; loadhq's
  # positive delta_a is the right aileron trailing edge down, the opposite
  # sense, so both signs change here.  Rudder (nose-left positive) and
  # elevator (trailing edge down positive) are the same in both.
  Cl_da: -0.14
  Cl_dr: -0.002
  Cn_beta: 0.049
  Cn_p: -0.045
  Cn_r: -0.16
  Cn_da: 0.009
  Cn_dr: -0.073

# The dimensional conditions (form: dimensional, docs/data-format.md): CR-2144's
# own form, per unit mass and inertia, body axes (x along the fuselage reference
# line, alpha the trim angle from it), lateral primed L' = (L + Ixz N/Ix) /
# (1 - Ixz^2/(Ix Iz)), N' likewise (Appendix A, p. A-18).  X_u, Z_u, M_u are
# CR-2144's X_u*, Z_u*, M_u* (the thrust and Mach effects in them).  Not printed,
# and not in CR-2144's equations (Appendix C): X_q, Y_p, Y_r (0).  Y_dr: CR-2144
# prints Y*_dr = Y_dr / V, given as Ystar_dr (docs/data-format.md).  L_da, N_da: the printed
# values with their signs changed (delta_a, above).  Density: the 1976 U.S.
# Standard Atmosphere at the altitude (not printed).  Trim elevator: 0.  CD
# (the trim drag coefficient, which X_u and X_w cannot separate from CD_V and
# CD_alpha): printed in Table II-1 for condition 1 only; for the others ASSUMED
# -X_u (stability axes) m/(rho S V), all of X_u* as trim drag (CD_V = 0), which is
# what Table II-1 shows for condition 1 (0.135 both ways); the modes depend on
# X_u only, not on the split.

report:                      # what `loadhq report` shows (docs/report.md)
  notes: >
    The bare airframe (no control system, no presets: no time histories or step
    rolls) at its first condition, the power approach at 1.4 Vs (CL 0.81 at 1 g):
    1.4^2 = 1.96 times that CL is the stall, so the turns are held to 1.8 g (alpha
    near 10 deg); the clean conditions fc2-fc8 (--condition) trim at these too.
    Rated as handling_qualities says (Class IV, Category B); fc1 itself, a
    terminal flight phase, is Category C (loadhq hq --category C).
  load_factors: [1, 1.4, 1.8]
  trim_load_factors: [1, 1.2, 1.4, 1.6, 1.8]
  matrices_load_factors: [1, 1.8]

conditions:                  # each section given replaces the top-level one
  - name: fc1
    configuration: power approach (flaps full, gear down, 230 gal tip tanks)   # the top level
  - name: fc1-dimensional
    configuration: power approach (flaps full, gear down, 230 gal tip tanks), the Table II-3/II-7 form of fc1
    flight_condition:          # Table II-2 (p. 22)
      altitude: 0
      mach: 0.204
      true_airspeed: 228
    mass:
      weight: 11800
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 12700
      iyy: 20700
      izz: 32001
      ixz: 480
    reference_trim:
      alpha_deg: 2.20
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.135                 # Table II-1 (p. 21)
      X_u: -0.0391
      X_w: 0.0815
      X_q: 0
      X_de: 0.516
      Z_u: -0.248
      Z_w: -0.936
      Z_wdot: 0
      Z_q: 0
      Z_de: -13.4
      M_u: 0.000318
      M_w: -0.00827
      M_wdot: -0.00152
      M_q: -0.694
      M_de: -4.19
      Y_v: -0.125
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0295             # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -5.49
      L_p: -2.03
      L_r: 0.641
      L_da: -6.01              # printed 6.01 (sign: see the header)
      L_dr: -0.0125
      N_beta: 0.667
      N_p: -0.116
      N_r: -0.207
      N_da: -0.0286              # printed 0.0286
      N_dr: -1.24
  - name: fc2
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 0
      mach: 0.242
      true_airspeed: 270
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: 5.20
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0422                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.00484
      X_w: 0.131
      X_q: 0
      X_de: 1.47
      Z_u: -0.153
      Z_w: -0.991
      Z_wdot: 0
      Z_q: 0
      Z_de: -16.2
      M_u: 0.000603
      M_w: -0.00669
      M_wdot: -0.00149
      M_q: -0.806
      M_de: -5.83
      Y_v: -0.111
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0301             # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -4.72
      L_p: -1.32
      L_r: 0.305
      L_da: -4.53              # printed 4.53 (sign: see the header)
      L_dr: 0.443
      N_beta: 0.940
      N_p: -0.112
      N_r: -0.173
      N_da: -0.134              # printed 0.134
      N_dr: -1.25
  - name: fc3
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 0
      mach: 0.4
      true_airspeed: 447
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: 0.900
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0204                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.0104
      X_w: 0.0562
      X_q: 0
      X_de: 0.620
      Z_u: -0.128
      Z_w: -1.73
      Z_wdot: 0
      Z_q: 0
      Z_de: -44.4
      M_u: 0.000283
      M_w: -0.0206
      M_wdot: -0.00140
      M_q: -1.37
      M_de: -16.0
      Y_v: -0.181
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0503               # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -8.02
      L_p: -2.15
      L_r: 0.320
      L_da: -12.6              # printed 12.6 (sign: see the header)
      L_dr: 1.57
      N_beta: 2.71
      N_p: -0.0512
      N_r: -0.291
      N_da: -0.165              # printed 0.165
      N_dr: -3.50
  - name: fc4
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 0
      mach: 0.7
      true_airspeed: 782
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: -0.900
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0385                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.0415
      X_w: -0.0211
      X_q: 0
      X_de: -2.65
      Z_u: -0.162
      Z_w: -3.59
      Z_wdot: 0
      Z_q: 0
      Z_de: -152
      M_u: -0.000760
      M_w: -0.0431
      M_wdot: 0
      M_q: -2.80
      M_de: -52.7
      Y_v: -0.338
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.102               # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -18.0
      L_p: -4.51
      L_r: 0.495
      L_da: -47.0              # printed 47.0 (sign: see the header)
      L_dr: 5.89
      N_beta: 10.6
      N_p: 0.0118
      N_r: -0.561
      N_da: -0.260              # printed 0.260
      N_dr: -12.6
  - name: fc5
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 20000
      mach: 0.3
      true_airspeed: 311
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: 9.40
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0698                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: 0.00477
      X_w: 0.0657
      X_q: 0
      X_de: 1.88
      Z_u: -0.114
      Z_w: -0.451
      Z_wdot: 0
      Z_q: 0
      Z_de: -11.3
      M_u: 0.000114
      M_w: -0.000728
      M_wdot: -0.000785
      M_q: -0.500
      M_de: -4.13
      Y_v: -0.0696
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0185              # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -4.06
      L_p: -0.820
      L_r: 0.214
      L_da: -3.14              # printed 3.14 (sign: see the header)
      L_dr: 0.287
      N_beta: 0.540
      N_p: -0.103
      N_r: -0.104
      N_da: -0.164              # printed 0.164
      N_dr: -0.883
  - name: fc6
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 20000
      mach: 0.55
      true_airspeed: 570
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: 0.800
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0214                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.00735
      X_w: 0.0391
      X_q: 0
      X_de: 0.500
      Z_u: -0.107
      Z_w: -1.25
      Z_wdot: 0
      Z_q: 0
      Z_de: -40.9
      M_u: -0.000183
      M_w: -0.0157
      M_wdot: -0.000541
      M_q: -0.981
      M_de: -14.2
      Y_v: -0.128
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0363              # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -7.42
      L_p: -1.56
      L_r: 0.256
      L_da: -11.7              # printed 11.7 (sign: see the header)
      L_dr: 1.39
      N_beta: 2.60
      N_p: -0.0383
      N_r: -0.204
      N_da: -0.121              # printed 0.121
      N_dr: -3.21
  - name: fc7
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 20000
      mach: 0.75
      true_airspeed: 778
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: -0.300
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0935                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.0511
      X_w: 0.00986
      X_q: 0
      X_de: -0.432
      Z_u: -0.0703
      Z_w: -1.80
      Z_wdot: 0
      Z_q: 0
      Z_de: -82.4
      M_u: -0.00151
      M_w: -0.0239
      M_wdot: -0.000207
      M_q: -1.56
      M_de: -28.7
      Y_v: -0.185
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0571               # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -9.89
      L_p: -2.23
      L_r: 0.328
      L_da: -24.0              # printed 24.0 (sign: see the header)
      L_dr: 3.20
      N_beta: 6.24
      N_p: -0.0141
      N_r: -0.318
      N_da: -0.195              # printed 0.195
      N_dr: -6.99
  - name: fc8
    configuration: clean (nominal)
    flight_condition:          # Table II-2 (p. 22)
      altitude: 40000
      mach: 0.65
      true_airspeed: 629
    mass:
      weight: 13700
    inertia:                   # Table II-2 (p. 22), body axes
      axes: body
      ixx: 23801
      iyy: 21101
      izz: 43802
      ixz: 480
    reference_trim:
      alpha_deg: 2.50
      delta_e_deg: 0
    derivatives:               # Table II-3 (p. 23) (longitudinal), Table II-7 (p. 27) (lateral)
      form: dimensional
      axes: body
      per_unit: true
      lateral: primed
      CD: 0.0319                 # ASSUMED: not printed; -X_u(stability axes) m/(rho S V), all of X_u* as trim drag
      X_u: -0.00355
      X_w: 0.0391
      X_q: 0
      X_de: 0.996
      Z_u: -0.0766
      Z_w: -0.696
      Z_wdot: 0
      Z_q: 0
      Z_de: -23.8
      M_u: -0.000183
      M_w: -0.00861
      M_wdot: -0.0000887
      M_q: -0.535
      M_de: -8.28
      Y_v: -0.0674
      Y_p: 0
      Y_r: 0
      Y_da: 0
      Ystar_dr: 0.0195               # as printed: Y*_dr = Y_dr / V (1/s per rad)
      L_beta: -5.08
      L_p: -0.877
      L_r: 0.179
      L_da: -7.13              # printed 7.13 (sign: see the header)
      L_dr: 0.808
      N_beta: 1.68
      N_p: -0.0428
      N_r: -0.110
      N_da: -0.118              # printed 0.118
      N_dr: -1.92
