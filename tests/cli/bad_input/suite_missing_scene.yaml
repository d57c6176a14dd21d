# Bad input fixture: a case naming a scene that is not there (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east, scene: nowhere.yaml}
