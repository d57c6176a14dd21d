# Bad input fixture: a suite name with a terminal escape (docs/errors.md).
name: "bad\e[2J"
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east}
