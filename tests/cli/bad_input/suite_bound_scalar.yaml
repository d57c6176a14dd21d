# Bad input fixture: a bound given as a number, not {min, max} (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: w, from: west, to: east, bounds: {contacts: 0}}
