# Bad input fixture: a case in mode `fast` (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east, mode: fast}
