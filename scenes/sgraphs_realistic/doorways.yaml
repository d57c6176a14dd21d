# Doorways of sgraphs_realistic/rooms_echo.yaml, as S-Graphs' DoorWays struct plus a width.
doorways:
  - {id: 100, room1_id: 1, room2_id: 2, door_pos_w: {x: 6.250202, y: 2.86974, z: 0.0}, width: 0.9}
  - {id: 101, room1_id: 2, room2_id: 3, door_pos_w: {x: 11.316448, y: 1.641894, z: 0.0}, width: 0.9}
  - {id: 102, room1_id: 1, room2_id: 4, door_pos_w: {x: 3.083205, y: 5.812757, z: 0.0}, width: 0.9}
  - {id: 103, room1_id: 2, room2_id: 4, door_pos_w: {x: 8.583469, y: 6.115259, z: 0.0}, width: 1}
  - {id: 104, room1_id: 3, room2_id: 4, door_pos_w: {x: 15.5629, y: 6.473195, z: 0.0}, width: 0.9}
  - {id: 105, room1_id: 4, room2_id: 5, door_pos_w: {x: 1.974794, y: 7.565313, z: 0.0}, width: 0.9}
  - {id: 106, room1_id: 4, room2_id: 7, door_pos_w: {x: 11.978683, y: 8.097421, z: 0.0}, width: 1}
  - {id: 107, room1_id: 5, room2_id: 6, door_pos_w: {x: 4.752775, y: 12.30351, z: 0.0}, width: 0.9}
  - {id: 108, room1_id: 6, room2_id: 7, door_pos_w: {x: 9.680502, y: 13.575341, z: 0.0}, width: 0.9}
  - {id: 109, room1_id: 7, room2_id: 8, door_pos_w: {x: 13.794963, y: 11.281902, z: 0.0}, width: 0.9}
