image: hallway_loop.pgm
resolution: 0.050
origin: [-2.300, -0.700, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
