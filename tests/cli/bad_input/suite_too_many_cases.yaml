name: big
defaults: {scene: two_rooms.yaml, robot: ../../../models/diffbot.urdf}
cases:
  - {id: a, random: {count: 60000, seed: 1}}
  - {id: b, random: {count: 60000, seed: 2}}
