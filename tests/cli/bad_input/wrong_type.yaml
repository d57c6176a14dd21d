# Bad input fixture: `rooms` is a number, not a list (README, "Bad input").
rooms: 5
