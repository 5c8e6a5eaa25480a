image: warehouse.pgm
mode: trinary
resolution: 0.05
origin: [-3, -7, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
start: [15.061, -1.475]
goal: [0.213, 44.034]
