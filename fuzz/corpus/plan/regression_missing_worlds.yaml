episodes: 5
