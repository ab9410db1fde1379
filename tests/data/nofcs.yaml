# A package with no control system, no presets, no handling_qualities and no
# report: section (issue 14, tests/cli_report_any.sh): the Ryan Navion of
# tests/data/navion.yaml (R. C. Nelson, Flight Stability and Automatic
# Control, 2nd ed., Appendix B; its assumed CL_max, 1 g trim and surface
# travel as there), without its nlsim presets.  `loadhq report` must give
# the generic page: basic at 1, 2 and 3 g, every section that does not apply
# left out with one line saying why, nothing of another aircraft.
name: Navion (Nelson), no control system
units: english
flight_condition:
  altitude: 0
  mach: 0.158
  density: 0.002377
  true_airspeed: 176
  gravity: 32.174
mass:
  weight: 2750
geometry:
  wing_area: 184
  span: 33.4
  mac: 5.7
inertia:
  axes: body
  ixx: 1048
  iyy: 3000
  izz: 3530
  ixz: 0
reference_trim:
  alpha_deg: 1.0
  delta_e_deg: 0
derivatives:
  CL_max: 1.6
  CL_alpha: 4.44
  CL_alphadot: 0
  CL_q: 3.8
  CL_de: 0.355
  CD: 0.05
  CD_alpha: 0.33
  Cm_alpha: -0.683
  Cm_alphadot: -4.36
  Cm_q: -9.96
  Cm_de: -0.923
  CY_beta: -0.564
  CY_dr: 0.157
  Cl_beta: -0.074
  Cl_p: -0.410
  Cl_r: 0.107
  Cl_dr: 0.107
  Cl_da: -0.134
  Cn_beta: 0.071
  Cn_p: -0.0575
  Cn_r: -0.125
  Cn_dr: -0.072
  Cn_da: -0.0035
surface_limits:
  delta_e_deg: [-25, 15]
  delta_r_deg: [-25, 25]
  delta_a_deg: [-20, 20]
