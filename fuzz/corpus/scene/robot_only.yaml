robot: {start: [0, 0], goal: [5, 0]}
