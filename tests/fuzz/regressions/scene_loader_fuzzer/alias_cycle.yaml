# A sequence that holds itself: the duplicate-key walk must end.
rooms: &r [*r]
