# Bad input fixture: nothing but this comment (docs/errors.md).
