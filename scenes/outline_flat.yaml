# A flat of rooms given by their outlines: an L-shaped living room with a column, a study
# whose corner is cut by a slanted wall, a kitchen of S-Graphs planes and a hall. Walls are
# 0.2 m thick; the doorways bridge them.
default_door_width: 0.9
wall_height: 2.5
rooms:
  - id: 1
    name: living
    contour: [[0, 0], [8, 0], [8, 4], [4, 4], [4, 8], [0, 8]]
    holes:
      - [[1.8, 1.8], [2.2, 1.8], [2.2, 2.2], [1.8, 2.2]]
  - id: 2
    name: kitchen
    room_length: {x: 3.8, y: 4.0, z: 0}
    room_center: {position: {x: 10.1, y: 2.0, z: 0}}
    x_planes: [{id: 21, nx: 1, ny: 0, nz: 0, d: -8.2}, {id: 22, nx: 1, ny: 0, nz: 0, d: -12}]
    y_planes: [{id: 23, nx: 0, ny: 1, nz: 0, d: 0}, {id: 24, nx: 0, ny: 1, nz: 0, d: -4}]
  - id: 3
    name: study
    contour: [[4.2, 4.2], [8, 4.2], [8, 6], [7, 8], [4.2, 8]]
  - id: 4
    name: hall
    contour: [[8.2, 4.2], [12, 4.2], [12, 8], [8.2, 8]]
doorways:
  - {id: 101, room1_id: 1, room2_id: 2, door_pos_w: {x: 8.1, y: 2.0, z: 0}, width: 0.9}
  - {id: 102, room1_id: 1, room2_id: 3, door_pos_w: {x: 4.1, y: 6.5, z: 0}, width: 0.9}
  - {id: 103, room1_id: 3, room2_id: 4, door_pos_w: {x: 8.1, y: 5.0, z: 0}, width: 0.9}
  - {id: 104, room1_id: 2, room2_id: 4, door_pos_w: {x: 10.0, y: 4.1, z: 0}, width: 0.9}
