# A defaults map that holds itself, and non-scalar keys in a case.
defaults: &d {scene: ../snav_paper.yaml, tolerances: *d}
cases:
  - {id: a, from: lab, to: office, ? [x]: 1}
  - &c {id: b, from: lab, to: office, bounds: {contacts: *c}}
