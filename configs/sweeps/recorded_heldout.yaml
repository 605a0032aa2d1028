# A socially integrated robot trained among recorded people who never saw a robot
# (docs/recorded.md): half of its training episodes are the paper's circle crossing, the other
# half are drawn from four of the five ETH/UCY scenes (replay: the people ignore the robot);
# the fifth scene is held out, as in the leave-one-out protocol of the prediction literature.
# Every model is evaluated in the paper's world (HO, HE) and on all ten recorded scenes; the
# held-out scene's rows are the ones that count (docs/recorded.md reads them).
# `sinav sweep configs/sweeps/recorded_heldout.yaml` (15 cells, about 45 minutes on 2 cores).
name: recorded_heldout
out: runs/sweeps/recorded_heldout
configs: [../socially_integrated.yaml]
seeds: 3
set:
  - train.total_steps=2000000
  - train.threads=1
  - observation.max_humans=7        # the closest 7 people, as the circle-crossing policies see
eval:
  scenarios: [circle_crossing_ho, circle_crossing_he, eth, hotel, univ, zara1, zara2,
              eth_reactive, hotel_reactive, univ_reactive, zara1_reactive, zara2_reactive]
  episodes: 100
  seed: 1000
variants:
  - {name: heldout_eth, set: ["scenario.name=circle_crossing*4+hotel+univ+zara1+zara2"]}
  - {name: heldout_hotel, set: ["scenario.name=circle_crossing*4+eth+univ+zara1+zara2"]}
  - {name: heldout_univ, set: ["scenario.name=circle_crossing*4+eth+hotel+zara1+zara2"]}
  - {name: heldout_zara1, set: ["scenario.name=circle_crossing*4+eth+hotel+univ+zara2"]}
  - {name: heldout_zara2, set: ["scenario.name=circle_crossing*4+eth+hotel+univ+zara1"]}
