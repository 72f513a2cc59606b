image: campus.png
resolution: 0.100
origin: [-0.800, -0.800, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
