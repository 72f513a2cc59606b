image: corridor.pgm
resolution: 0.050
origin: [-0.700, -0.850, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
