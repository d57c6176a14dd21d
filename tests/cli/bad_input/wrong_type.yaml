# Bad input fixture: `rooms` is a number, not a list (docs/errors.md).
rooms: 5
