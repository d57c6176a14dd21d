# Bad input fixture: two cases with the id west-east (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: west-east, from: west, to: east}
  - {id: west-east, from: east, to: west}
