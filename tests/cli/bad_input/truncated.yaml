# Bad input fixture: the file cut off in the middle of the second room (docs/errors.md).
rooms:
  - id: 1
    name: west
    room_length: {x: 4, y: 4, z: 0}
    room_center: {position: {x: 2, y: 2, z: 0}}
    x_planes:
      - {id: 10, nx: 1, ny: 0, nz: 0, d: 0}
      - {id: 11, nx: 1, ny: 0, nz: 0, d: -4}
    y_planes:
      - {id: 12, nx: 0, ny: 1, nz: 0, d: 0}
      - {id: 13, nx: 0, ny: 1, nz: 0, d: -4}
  - id: 2
    name: east
    room_length: {x: 4, y: 4, z: 0}
    room_center: {position: {x: 6.2, y: 2, z: 0}}
