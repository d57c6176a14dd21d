# Bad input fixture: a Graph dump whose room has edges to three planes (docs/errors.md).
name: Prior
nodes:
- id: 1001
  type: Plane
  attributes:
  - name: Geometric_info
    str_value: ''
    fl_value: [1, 0, 0, 0]
- id: 1002
  type: Plane
  attributes:
  - name: Geometric_info
    str_value: ''
    fl_value: [1, 0, 0, -4]
- id: 1003
  type: Plane
  attributes:
  - name: Geometric_info
    str_value: ''
    fl_value: [0, 1, 0, 0]
- id: 1
  type: Finite Room
  attributes:
  - name: Geometric_info
    str_value: ''
    fl_value: [2, 2, 0]
  - name: name
    str_value: hall
    fl_value: []
edges:
- origin_node: 1
  target_node: 1001
  edge_id: 1
  attributes: []
- origin_node: 1
  target_node: 1002
  edge_id: 2
  attributes: []
- origin_node: 1
  target_node: 1003
  edge_id: 3
  attributes: []
