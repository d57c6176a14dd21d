# Bad input fixture: a misspelt top-level key, `defualts` (README, "Bad input").
name: bad
defualts:
  scene: two_rooms.yaml
cases:
  - {id: w, scene: two_rooms.yaml, robot: ../../../models/diffbot.urdf, from: west, to: east}
