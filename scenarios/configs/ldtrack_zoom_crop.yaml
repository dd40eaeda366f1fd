# LDTrack with the zoomed centre crop in every frame and the ninth session's threshold
# (MODEL_CARD.md "ninth session"), without detection support: a second pass of the network over
# the centre 40 % of each frame's width and height, magnified to the input size, finds the people
# far down a corridor or a room that the full frame misses; its boxes join the frame's box queries.
# Chosen on the five validation seeds (front camera, 11 scenarios): MOTA 0.473 -> 0.579 over the
# stage-10 settings, at about half the single-pass frame rate (14.5 frames/s on one thread). The
# committed defaults (crop in every other frame, zoom_sigma 0.45, detection support; "eleventh
# session") replaced it; this file keeps its values explicit so its results stay as measured
# (birth_ioa 0 too: the thirteenth session's birth rule needs support).
# Use: ldtrack run ... --config scenarios/configs/ldtrack_zoom_crop.yaml
ldtrack:
  zoom_crop: 0.4
  sigma_cls: 0.45
  zoom_every: 1
  zoom_sigma: 0
  support_iou: 0
  birth_ioa: 0
