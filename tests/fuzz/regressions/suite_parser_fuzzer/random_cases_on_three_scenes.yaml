# Twelve random cases on three scenes: each built its scene's map again, which under ASan
# on a busy machine took an input of the fixed set past libFuzzer's 30 s limit.
name: cost
defaults: {random: {count: 4, seed: 21, clearance: 0.45}}
cases:
  - {id: a1, scene: ../snav_paper.yaml}
  - {id: a2, scene: ../snav_paper.yaml}
  - {id: a3, scene: ../snav_paper.yaml}
  - {id: a4, scene: ../snav_paper.yaml}
  - {id: b1, scene: ../large_building.yaml}
  - {id: b2, scene: ../large_building.yaml}
  - {id: b3, scene: ../large_building.yaml}
  - {id: b4, scene: ../large_building.yaml}
  - {id: c1, scene: ../outline_flat.yaml}
  - {id: c2, scene: ./../outline_flat.yaml}
  - {id: c3, scene: ../suites/../outline_flat.yaml}
  - {id: c4, scene: ../outline_flat.yaml, random_doors: {count: 2, rate: 0.1}}
