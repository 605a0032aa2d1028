configs: [a.yaml]
seeds: 2
variants:
  - {name: x}
