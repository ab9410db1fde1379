# The seed's Appendix F (Riemer 1984): the frequency responses of the A-7D at
# 15,000 ft, M 0.6, one output against one pilot input, each at one load factor
# and configuration (docs/figures.md).  `loadhq bode --seed-figure ID` draws one.
# Format: docs/data-format.md (Figure lists).
name: Riemer (1984) Appendix F frequency responses
aircraft: a7d.yaml     # relative to this file
compat: riemer1984     # the profile the figures were computed with (--compat wins)
figures:
  - {id: F1, n: 1, fcs: mechanical, out: alpha, in: delta_ep}
  - {id: F2, n: 1, fcs: full, out: alpha, in: delta_ep}
  - {id: F3, n: 2, fcs: mechanical, out: alpha, in: delta_ep}
  - {id: F4, n: 2, fcs: full, out: alpha, in: delta_ep}
  - {id: F5, n: 3, fcs: mechanical, out: alpha, in: delta_ep}
  - {id: F6, n: 3, fcs: full, out: alpha, in: delta_ep}
  - {id: F7, n: 1, fcs: mechanical, out: phi, in: delta_rp}
  - {id: F8, n: 1, fcs: full, out: phi, in: delta_rp}
  - {id: F9, n: 1, fcs: mechanical, out: beta, in: delta_rp}
  - {id: F10, n: 1, fcs: full, out: beta, in: delta_rp}
  - {id: F11, n: 2, fcs: mechanical, out: phi, in: delta_rp}
  - {id: F12, n: 2, fcs: full, out: phi, in: delta_rp}
  - {id: F13, n: 2, fcs: mechanical, out: beta, in: delta_rp}
  - {id: F14, n: 2, fcs: full, out: beta, in: delta_rp}
  - {id: F15, n: 3, fcs: mechanical, out: phi, in: delta_rp}
  - {id: F16, n: 3, fcs: full, out: phi, in: delta_rp}
  - {id: F17, n: 3, fcs: mechanical, out: beta, in: delta_rp}
  - {id: F18, n: 3, fcs: full, out: beta, in: delta_rp}
  - {id: F19, n: 1, fcs: mechanical, out: p, in: delta_ap}
  - {id: F20, n: 1, fcs: full, out: p, in: delta_ap}
  - {id: F21, n: 1, fcs: mechanical, out: beta, in: delta_ap}
  - {id: F22, n: 1, fcs: full, out: beta, in: delta_ap}
  - {id: F23, n: 2, fcs: mechanical, out: p, in: delta_ap}
  - {id: F24, n: 2, fcs: full, out: p, in: delta_ap}
  - {id: F25, n: 2, fcs: mechanical, out: beta, in: delta_ap}
  - {id: F26, n: 2, fcs: full, out: beta, in: delta_ap}
  - {id: F27, n: 3, fcs: mechanical, out: p, in: delta_ap}
  - {id: F28, n: 3, fcs: full, out: p, in: delta_ap}
  - {id: F29, n: 3, fcs: mechanical, out: beta, in: delta_ap}
  - {id: F30, n: 3, fcs: full, out: beta, in: delta_ap}
  - {id: F31, n: 3, fcs: mechanical, out: alpha, in: delta_ap}
  - {id: F32, n: 3, fcs: full, out: alpha, in: delta_ap}
  - {id: F33, n: 3, fcs: mechanical, out: alpha, in: delta_rp}
  - {id: F34, n: 3, fcs: full, out: alpha, in: delta_rp}
  - {id: F35, n: 3, fcs: mechanical, out: q, in: delta_ap}
  - {id: F36, n: 3, fcs: full, out: q, in: delta_ap}
  - {id: F37, n: 3, fcs: mechanical, out: q, in: delta_rp}
  - {id: F38, n: 3, fcs: full, out: q, in: delta_rp}
  - {id: F39, n: 3, fcs: mechanical, out: beta, in: delta_ep}
  - {id: F40, n: 3, fcs: full, out: beta, in: delta_ep}
  - {id: F41, n: 3, fcs: mechanical, out: p, in: delta_ep}
  - {id: F42, n: 3, fcs: full, out: p, in: delta_ep}
  - {id: F43, n: 3, fcs: mechanical, out: r, in: delta_ep}
  - {id: F44, n: 3, fcs: full, out: r, in: delta_ep}
  - {id: F45, n: 3, fcs: mechanical, out: phi, in: delta_ep}
  - {id: F46, n: 3, fcs: full, out: phi, in: delta_ep}
