# A socially integrated robot that does not rely on being avoided (docs/recorded.md): trained in
# the circle crossing with a share of humans who do not see the robot (orca_unaware), then
# evaluated in the paper's world (HO, HE) and among the recorded ETH/UCY people, who never saw a
# robot (replay). None of the recorded scenes is used in training. Early stop as in
# configs/sweeps/learning.yaml. `sinav sweep configs/sweeps/recorded_safety.yaml`.
name: recorded_safety
out: runs/sweeps/recorded_safety
configs: [../socially_integrated.yaml]
seeds: 3
set:
  - train.converge_success_rate=0.95
  - train.converge_updates=20
  - train.threads=1
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he, eth, hotel, univ, zara1, zara2,
              eth_reactive, hotel_reactive, univ_reactive, zara1_reactive, zara2_reactive]
  episodes: 100
  seed: 1000
variants:
  - {name: unaware_0.5, set: [scenario.humans_distribution.unaware_share=0.5]}
  - {name: unaware_1, set: [scenario.humans_distribution.unaware_share=1]}
