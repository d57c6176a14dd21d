name: path-modes
defaults: {scene: ../../../scenes/snav_paper.yaml, robot: ../../../models/diffbot.urdf}
cases:
  - {id: a, path: path_kitchen.csv, modes: [sps, irrt]}
