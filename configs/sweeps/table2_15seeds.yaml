# Table II's three learned methods over the paper's 15 seeds, 2 M env steps each: 45 cells.
# Evaluate a finished cell with `sinav eval --policy RUN_DIR/model.pt`.
name: table2_15seeds
out: runs/sweeps/table2_15seeds
configs:
  - ../socially_integrated.yaml
  - ../socially_aware_k0.yaml
  - ../socially_aware_k15.yaml
seeds: 15
set: [train.total_steps=2000000, train.threads=1]
