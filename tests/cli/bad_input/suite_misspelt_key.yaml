# Bad input fixture: `bonds` for `bounds`, a bound silently dropped (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - id: w
    from: west
    to: east
    bonds: {contacts: {max: 0}}
