# A tiny suite for the Python module's tests: one driven case and one NoRoute, on the paper map.
name: python-tiny
defaults:
  scene: ../../scenes/snav_paper.yaml
  robot: ../../models/diffbot.urdf
  iterations: 1000
  max_time: 150
cases:
  - id: kitchen-to-lounge
    from: kitchen
    to: lounge
    bounds:
      contacts: {max: 0}
  - id: lounge-cut-off
    from: kitchen
    to: lounge
    expect: NoRoute
    block: [109]
