# Keys that are not scalars, and a key written twice inside one.
rooms:
  - id: 1
    ? [name, name]
    : x
    ? {a: 1, a: 2}
    : y
