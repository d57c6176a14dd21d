# Bad input fixture: nothing but this comment (README, "Bad input").
