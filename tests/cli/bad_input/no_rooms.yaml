# Bad input fixture: an empty rooms list (README, "Bad input").
rooms: []
doorways: []
