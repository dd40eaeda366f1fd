expectations:
  ldtrack:
    MOTA: ">= 0.5"
    IDF1: ">= 0.6"
  sort:
    HOTA: "> 0.2"
tiers:
  short:
    frames: 30
    cameras: [front]
    width: 320
    height: 240
    expectations:
      ldtrack: {MOTA: ">= 0.3"}
