header:
  frame_id: map
poses:
- header:
    frame_id: map
  pose:
    orientation:
      w: 1.0
