name: path-random
defaults: {scene: ../../../scenes/snav_paper.yaml, robot: ../../../models/diffbot.urdf}
cases:
  - {id: a, path: path_kitchen.csv, random: {count: 2, seed: 1}}
