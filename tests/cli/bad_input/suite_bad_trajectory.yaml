name: bad-trajectory
cases:
  - {id: a, scene: ../../../scenes/snav_paper.yaml, robot: ../../../models/diffbot.urdf, from: kitchen, to: lounge, trajectory: yes}
