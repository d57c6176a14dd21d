# The robot suite: robots of four builds drive the same random queries on each bundled
# building, at the harness's default tracker and planning margin (each robot's speed limits
# come from its URDF or its profile, its margin from its measured tracking bound; nothing is
# tuned per robot). Pass: Success with no contact, and on straight stretches a measured speed
# within 10% of the commanded one.
#   - diffbot: the project's own two-wheel base with one caster.
#   - TurtleBot3 Burger: ROBOTIS's own URDF, unchanged (0.22 m/s from its profile).
#   - caster rover: two driven wheels, casters front and rear (after the Pioneer 3-DX).
#   - Jackal-like: a four-wheel skid steer written after the Clearpath Jackal's published
#     dimensions (no URDF of it ships here).
# CI runs one shard of it (`snav regress robots.yaml --shard 0/40`); BENCHMARKS.md has the
# full run. One planning budget for all (4000 iterations per subproblem): a base 0.67 m
# across leaves 6 cm of play in a 0.9 m doorway, and 1500 iterations miss that slot for
# about 1 query in 12.
name: robots
defaults:
  iterations: 4000
  max_time: 900  # the Burger at 0.22 m/s crosses the large building in about 8 minutes
  random: {count: 200, seed: 21, clearance: 0.45}
  bounds:
    contacts: {max: 0}
    motion.speed_ratio: {min: 0.9, max: 1.1}
cases:
  - {id: diffbot-paper, robot: ../../models/diffbot.urdf, scene: ../snav_paper.yaml}
  - {id: burger-paper, robot: ../../models/turtlebot3/turtlebot3_burger.urdf, scene: ../snav_paper.yaml}
  - {id: rover-paper, robot: ../../models/caster_rover.urdf, scene: ../snav_paper.yaml}
  - {id: jackal-paper, robot: ../../models/jackal_like.urdf, scene: ../snav_paper.yaml}
  - {id: diffbot-large, robot: ../../models/diffbot.urdf, scene: ../large_building.yaml}
  - {id: burger-large, robot: ../../models/turtlebot3/turtlebot3_burger.urdf, scene: ../large_building.yaml}
  - {id: rover-large, robot: ../../models/caster_rover.urdf, scene: ../large_building.yaml}
  - {id: jackal-large, robot: ../../models/jackal_like.urdf, scene: ../large_building.yaml}
