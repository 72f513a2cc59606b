# A ROS map YAML with no resolution field (CLI test: the error must name this file).
image: ../maps/small.pgm
origin: [1.0, -2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
