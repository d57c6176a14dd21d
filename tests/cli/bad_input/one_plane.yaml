# Bad input fixture: a room with one x-plane and no y-planes (docs/errors.md).
rooms:
  - id: 1
    name: west
    room_length: {x: 4, y: 4, z: 0}
    room_center: {position: {x: 2, y: 2, z: 0}}
    x_planes:
      - {id: 10, nx: 1, ny: 0, nz: 0, d: 0}
    y_planes: []
  - id: 2
    name: east
    room_length: {x: 4, y: 4, z: 0}
    room_center: {position: {x: 6.2, y: 2, z: 0}}
    x_planes:
      - {id: 20, nx: 1, ny: 0, nz: 0, d: -4.2}
      - {id: 21, nx: 1, ny: 0, nz: 0, d: -8.2}
    y_planes:
      - {id: 22, nx: 0, ny: 1, nz: 0, d: 0}
      - {id: 23, nx: 0, ny: 1, nz: 0, d: -4}
doorways:
  - {id: 100, room1_id: 1, room2_id: 2, door_pos_w: {x: 4.1, y: 2, z: 0}, width: 0.9}
