# Bad input fixture: a misspelt top-level key, `defualts` (docs/errors.md).
name: bad
defualts:
  scene: two_rooms.yaml
cases:
  - {id: w, scene: two_rooms.yaml, robot: ../../../models/diffbot.urdf, from: west, to: east}
