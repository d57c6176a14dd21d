header:
  frame_id: map
poses:
- pose:
    position: {x: 1.0, y: 3.0}
- pose:
    position: {x: 0x4, y: 3.0}
