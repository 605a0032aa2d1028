# People who stand (docs/adaptation.md, "People who stand"): the three learned robots of Table II
# trained on the paper's circle crossing alone (`paper`) and with a quarter of the episodes from
# pedestrian_zone, whose standing pairs (0.1 m/s) the circle crossing never has (`zone`), in the
# default world; each evaluated on Table II's scenes, both standing pairs and the adaptation
# benchmark. `sinav sweep configs/sweeps/standing_safety.yaml --task I`, then `--report`.
name: standing_safety
out: runs/sweeps/standing_safety
configs: [../socially_integrated.yaml, ../socially_aware_k0.yaml, ../socially_aware_k15.yaml]
seeds: 5
set:
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he, standing_prox, standing_noprox, passing_prox]
  episodes: 100
  seed: 1000
  adaptation: true
variants:
  - {name: paper, set: []}
  - {name: zone, set: ["scenario.name=circle_crossing*3+pedestrian_zone*1"]}
