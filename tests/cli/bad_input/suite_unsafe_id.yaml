# Bad input fixture: a case id that is a shell injection; ids name files (docs/errors.md).
name: bad
defaults:
  scene: two_rooms.yaml
  robot: ../../../models/diffbot.urdf
  iterations: 500
cases:
  - {id: "x';touch${IFS}PWNED;'", from: west, to: east}
