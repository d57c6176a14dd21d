# The paper map in depth: named queries and random pairs in each of the paper's three modes,
# doorways cut from the semantic graph, and doors that move in the simulation while the
# robot drives (the planner is not told: the robot sees a closed door with its lidar, cuts
# it from the semantic graph and replans; with `replan: false` it is blind and drives into
# it). Iteration-bounded, so every case repeats exactly from its seed.
name: paper
defaults:
  scene: ../snav_paper.yaml
  robot: ../../models/diffbot.urdf
  iterations: 1500
  max_time: 120
cases:
  # Across the building, in each mode.
  - id: kitchen-to-lounge
    from: kitchen
    to: lounge
    modes: [irrt, sgraphs, sps]
    iterations: 4000
    bounds:
      contacts: {max: 0}
  - id: lab-to-office
    from: lab
    to: office
    modes: [irrt, sgraphs, sps]
    iterations: 8000  # plain IRRT* over the whole map misses this one at 4000 for a 0.29 m disc
    bounds:
      contacts: {max: 0}
  - id: storage-to-lobby
    from: storage
    to: lobby
    modes: [irrt, sgraphs, sps]
    iterations: 4000
    bounds:
      contacts: {max: 0}
  # Random start/goal pairs in different rooms in S-Nav's own mode, and plain IRRT* on the
  # same pairs (same random seed) for comparison: over the whole map it needs several times
  # the iterations to find every pair's path.
  - id: random
    random: {count: 20, seed: 11, clearance: 0.45}
    iterations: 4000
    seed: 100
    bounds:
      contacts: {max: 0}
      cross_track_error_m.max: {max: 0.2}
      ratio_to_optimum: {max: 1.10}
  - id: random-irrt
    random: {count: 20, seed: 11, clearance: 0.45}
    mode: irrt
    iterations: 16000
    seed: 100
    bounds:
      contacts: {max: 0}
      cross_track_error_m.max: {max: 0.2}
  # Semantic edits: the direct doorway cut, the route goes round through the lab and storage.
  - id: detour-106-blocked
    from: kitchen
    to: lounge
    block: [106]
    bounds:
      contacts: {max: 0}
  - id: lounge-cut-off
    from: kitchen
    to: lounge
    block: [109]
    expect: NoRoute
  # Doors moving in the simulation.
  - id: door-closes-behind
    from: kitchen
    to: lounge
    doors: [{id: 102, close_at: 20}]
    bounds:
      contacts: {max: 0}
  - id: door-reopens-in-time
    from: kitchen
    to: lounge
    doors: [{id: 109, close_at: 0, open_at: 12}]
    bounds:
      contacts: {max: 0}
  - id: closed-door-ahead
    from: kitchen
    to: lounge
    doors: [{id: 109, close_at: 0}]
    expect: NoRoute  # the lounge's only doorway: seen closed, no route is left, robot stops
    bounds:
      contacts: {max: 0}
      perception.false_detections: {max: 0}
  - id: closed-door-ahead-blind
    from: kitchen
    to: lounge
    doors: [{id: 109, close_at: 0}]
    replan: false
    expect: Collision
  # Closed as the robot comes near: seen, cut, and a detour round through the lab.
  - id: door-106-closes-ahead
    from: kitchen
    to: lounge
    doors: [{id: 106, close_within: 2.5}]
    bounds:
      contacts: {max: 0}
      perception.detection_count: {min: 1, max: 1}
      perception.false_detections: {max: 0}
      detour.ratio: {max: 1.7}  # it learns of the closure at the door and drives back
  - id: door-106-closes-ahead-reopens
    from: kitchen
    to: lounge
    doors: [{id: 106, close_within: 2.5, open_within: 1.0}]
    bounds:
      contacts: {max: 0}
  # Two doorways of the building closing at random times (a Poisson process, 0.05 per s),
  # each open again 20 s later; the robot deals with whatever it meets.
  - id: random-closures
    from: kitchen
    to: lounge
    random_doors: {count: 2, rate: 0.05, seed: 6, reopen_after: 20}  # 100 shut at 0.9 s: seen, detour
    bounds:
      contacts: {max: 0}
      perception.false_detections: {max: 0}
