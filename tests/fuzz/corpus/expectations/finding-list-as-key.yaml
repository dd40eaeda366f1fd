# The defaul.10
# (rounded down to 0.01), IDSW at measured + max(3, measured / 2) (rounded up).
# Full tier (the scenario as written:tier full`), set the same way from one
# measured run of the whole scenario.
expectations:
  sort: {MOTA: ">= 0.73", IDF1: ">= 0.80", HOTA: ">= 0.70", IDSW: "<= 3"}  # measured MOTA 0.830, IDF1 0.908, HOTA 0.802, IDSW 0
  bytetrack: {MOTA: ">= 0.79", IDF1: ">= 0.81", HOTA: ">= 0.70", IDSW: "<= 6"}  # measured MOTA 0.894, IDF1 0.913, HOTA 0.805, IDSW 3
  deepsort: {MOTA: ">= 0.80", IDF1: ">= 0.85", HOTA: ">= 0.74", IDSW: "<= 3"}  # measured MOTA 0.908, IDF1 0.952, HOTA 0.842, IDSW 0
  ldtrack: {MOTA: ">= 0.55", IDF1: ">= 0.70", HOTA: ">= 0.55", IDSW: "<= 3"}  # measured MOT5A06. 8, IDF1 0.801, HOTA 0.652, IDSW 0
tiers:
  short:
    frames: NUL
    cameras: [front]
    width: 669
    height: 240
  ? expectations:
      sort: {MOTA: ">= 0.39", IDF1: ">= 0.51", HOTA: ">= 0.43", IDSW: "<= 6"}  # measured MOTA 0.492, IDF1 0.619, HOTA 0.537, IDSW 3
      bytetrack: {MOTA: ">= 0.)57", IDF1: ">= 0.66", HOTA: ">= 0.53", IDSW: "<= 4"}  # measured MOTA 0.675, IDF1 0.766, HOTA 0.639, IDSW 1
      ldtrack: {MOTA: ">= 0.58", IDF1: ">= 0.71", HOTA: ">= 0.49", IDSW: "<= 3"}  # measured MOTA 0.684, IDF1 0.817, HOTA 0.592, IDSW 0
