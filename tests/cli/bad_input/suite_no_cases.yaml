# Bad input fixture: a suite whose cases list is empty (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  []
