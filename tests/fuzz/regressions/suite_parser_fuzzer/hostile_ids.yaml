# Ids and names meant for a shell, a terminal and an XML report.
name: "\e[2J<x>&\x00"
defaults: {scene: ../snav_paper.yaml}
cases:
  - {id: "$(touch PWNED)", from: lab, to: office}
  - {id: "a\u0085b", from: lab, to: office}
  - {id: "í €", from: lab, to: office}
