# The smoke suite: fast, reproducible (iteration-bounded) cases on the paper map.
name: smoke
defaults:
  scene: ../snav_paper.yaml
  robot: ../../models/diffbot.urdf
  iterations: 1000
  max_time: 150  # the door case detours: 34 m at a speed that slows near walls and in bends
cases:
  - id: kitchen-to-lounge
    from: kitchen
    to: lounge
    bounds:
      contacts: {max: 0}
      cross_track_error_m.max: {max: 0.15}
  - id: lab-to-office
    from: lab
    to: office
    mode: sgraphs
    iterations: 4000  # one problem over all of F_R needs more than a subproblem
    bounds:
      contacts: {max: 0}
  - id: lounge-cut-off
    from: kitchen
    to: lounge
    expect: NoRoute
    block: [109]
  - id: door-closes-ahead
    from: kitchen
    to: lounge
    doors: [{id: 106, close_within: 2.5}]  # seen with the lidar: cut and a detour
    bounds:
      contacts: {max: 0}
      perception.detection_count: {min: 1, max: 1}
      perception.false_detections: {max: 0}
