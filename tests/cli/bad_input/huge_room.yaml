# Bad input fixture: one room 9 km across, as a scene in millimetres would be (docs/errors.md).
rooms:
  - id: 1
    name: west
    room_length: {x: 9000, y: 9000, z: 0}
    room_center: {position: {x: 4500, y: 4500, z: 0}}
    x_planes:
      - {id: 10, nx: 1, ny: 0, nz: 0, d: 0}
      - {id: 11, nx: 1, ny: 0, nz: 0, d: -9000}
    y_planes:
      - {id: 12, nx: 0, ny: 1, nz: 0, d: 0}
      - {id: 13, nx: 0, ny: 1, nz: 0, d: -9000}
doorways: []
