# Bad input fixture: an empty rooms list (docs/errors.md).
rooms: []
doorways: []
