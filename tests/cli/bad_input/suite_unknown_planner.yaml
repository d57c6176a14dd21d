name: unknown-planner
defaults: {scene: two_rooms.yaml, robot: ../../../models/diffbot.urdf}
cases:
  - {id: a, from: west, to: east, planner: bitstr}
