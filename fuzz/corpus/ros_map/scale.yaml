image: map.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.3]
negate: 1
occupied_thresh: 0.5
free_thresh: 0.2
mode: scale
