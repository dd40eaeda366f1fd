ldtrack:
  sigma_cls: 0.45
  sigma_iou: 0.4
  weights: ""
