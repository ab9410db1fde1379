# Synthetic jet trainer for the unit-conversion test (not a real aircraft):
# scalar derivatives only, body-axis inertias.  The SI twin of twin-english.yaml, converted with 1 ft = 0.3048 m, 1 lb = 4.4482216152605 N, 1 slug = 14.593902937206 kg, written to 12 significant digits.
name: Synthetic trainer (SI)
units: si
flight_condition:
  altitude: 6096        # m
  mach: 0.5
  density: 0.652984962904        # kg/m^3
  true_airspeed: 158.09976      # m/s
  gravity: 9.8066352         # m/s^2
mass:
  mass: 5443.11665464           # kg
geometry:
  wing_area: 23.22576     # m^2
  span: 10.668
  mac: 2.4384
inertia:
  axes: body                     # kg m^2
  ixx: 10846.5435867
  iyy: 33895.4487083
  izz: 40674.5384499
  ixz: 1084.65435867
reference_trim:
  alpha_deg: 3.0
  delta_e_deg: -2.0
derivatives:
  CL_V: 0.02
  CL_alpha: 4.8
  CL_alphadot: 1.5
  CL_q: 4.0
  CL_de: 0.45
  CD: 0.03
  CD_V: 0.01
  CD_alpha: 0.3
  CD_de: 0.02
  Cm_V: 0.004
  Cm_alpha: -0.6
  Cm_alphadot: -3.0
  Cm_q: -12.0
  Cm_de: -1.1
  CY_beta: -0.9
  CY_p: 0.05
  CY_r: 0.4
  CY_dr: 0.18
  CY_da: 0.01
  Cl_beta: -0.09
  Cl_p: -0.40
  Cl_r: 0.12
  Cl_dr: 0.02
  Cl_da: -0.08
  Cn_beta: 0.12
  Cn_p: -0.03
  Cn_r: -0.25
  Cn_dr: -0.09
  Cn_da: 0.005
