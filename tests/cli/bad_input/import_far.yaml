image: import_open.pgm
resolution: 0.05
origin: [9999, -9999, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
