# Bad input fixture: a bound whose min exceeds its max (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east, bounds: {contacts: {min: 2, max: 1}}}
