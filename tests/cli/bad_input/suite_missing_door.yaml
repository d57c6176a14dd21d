# Bad input fixture: a door event on doorway 999, which the scene lacks (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east, doors: [{id: 999, close_at: 1}]}
