# Bad input fixture: a start point inside the wall between the rooms (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: '4.1,0.5', to: east}
