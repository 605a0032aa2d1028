robot: {start: [-4, 0], goal: [4, 0], v_pref: 1.0, radius: 0.3}
humans:
  - {start: [3, 0.2], goal: [-5, 0.2], v_pref: 0.8, r_prox: 0.5, c: 0.5}
  - {start: [0, 3], goal: [0, -3], v_pref: 0.7, r_prox: 0.2, c: 0.5}
