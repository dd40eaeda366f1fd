# LDTrack with the zoomed centre crop (tracking.zoom_crop, MODEL_CARD.md "ninth session"): a
# second pass of the network over the centre 40 % of each frame's width and height, magnified to
# the input size, finds the people far down a corridor or a room that the full frame misses; its
# boxes join the frame's box queries. The added boxes need a higher birth threshold. Chosen on the
# five validation seeds (front camera, 11 scenarios): MOTA 0.473 -> 0.579 over the committed
# weights' own settings (every camera, seeds 3-4: +0.05-0.07), at about half the frame rate (a
# second network pass per frame). Not yet the default: 9 of 14 Table 1 test-seed rows lose MOTA.
# Use: ldtrack run ... --config scenarios/configs/ldtrack_zoom_crop.yaml
ldtrack:
  zoom_crop: 0.4
  sigma_cls: 0.45
