# LDTrack in one network pass per frame: no zoomed centre crop and no detection support, the
# committed defaults until the eleventh session (MODEL_CARD.md, "eleventh session"), so also
# without the thirteenth session's birth rule, which needs support (birth_ioa with birth_support:
# without support it would stop every birth inside a track). About 29
# frames/s on one thread against about 16 for the defaults (ldtrack_benchmark,
# BM_InferenceCommittedSinglePass against BM_InferenceCommitted), for lower MOTA in the crowds.
# Use: ldtrack run ... --config scenarios/configs/ldtrack_single_pass.yaml
ldtrack:
  zoom_crop: 0
  support_iou: 0
  birth_ioa: 0
