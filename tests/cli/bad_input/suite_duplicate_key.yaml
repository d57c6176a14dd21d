# Bad input fixture: a case with `mode` twice: YAML would keep the first (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - id: w
    from: west
    to: east
    mode: sps
    mode: irrt
