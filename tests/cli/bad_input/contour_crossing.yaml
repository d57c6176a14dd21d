rooms:
  - id: 1
    name: hall
    contour: [[0, 0], [4, 4], [4, 0], [0, 4]]
