# A-7D flight test, 15,000 ft, 0.6 IMN (Riemer 1984, Chapter IV): Table 4-2 (equilibrium
# conditions in steady level turns) and Table 4-3 (modal characteristics; pilot estimates
# marked).  "These values are generally within 10% of the predicted values" (the seed).
name: A-7D flight test (Riemer 1984, Tables 4-2 and 4-3)
equilibrium:               # Table 4-2; weight lb, angles deg, rates deg/s
  - {n: 1, weight: 26500, alpha_deg: 4.0, p_deg_s: 0, q_deg_s: 0, r_deg_s: 0, elevator_deg: 0}
  - {n: 2, weight: 25370, alpha_deg: 6.7, p_deg_s: -0.8, q_deg_s: 4.0, r_deg_s: 1.8, elevator_deg: 5.6}
  - {n: 3, weight: 24550, alpha_deg: 9.9, p_deg_s: -1.5, q_deg_s: 7.4, r_deg_s: 2.4, elevator_deg: 6.6}
modes:                     # Table 4-3; omega_n rad/s, T_d s, n_alpha g/rad
  - {mode: short_period, n: 1, fcs: mechanical, omega_n: 2.83, zeta: 0.27, T_d: 2.3}
  - {mode: short_period, n: 1, fcs: full, zeta: 0.6, pilot_estimate: true, n_alpha: 22.9}
  - {mode: short_period, n: 2, fcs: full, zeta: 0.6, pilot_estimate: true}
  - {mode: short_period, n: 3, fcs: mechanical, n_alpha: 22.5}
  - {mode: short_period, n: 3, fcs: full, zeta: 0.5, pilot_estimate: true, n_alpha: 34.9}
  - {mode: dutch_roll, n: 1, fcs: mechanical, omega_n: 2.13, zeta: 0.187, T_d: 3.0, phi_beta: 4.3}
  - {mode: dutch_roll, n: 1, fcs: full, omega_n: 2.11, zeta: 0.303, T_d: 3.2, phi_beta: 3.1}
  - {mode: dutch_roll, n: 2, fcs: mechanical, omega_n: 2.53, zeta: 0.136, T_d: 2.5, phi_beta: 2.3}
  - {mode: dutch_roll, n: 3, fcs: mechanical, omega_n: 2.79, zeta: 0.206, T_d: 2.3, phi_beta: 3.6}
