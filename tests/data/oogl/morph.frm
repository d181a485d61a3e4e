# Meshview FRAMES: three keyframes of one square; the last lifts a corner into w.
FRAMES
3
4MESH
2 2
0 0 0 0
1 0 0 0
0 1 0 0
1 1 0 0
4MESH
2 2
0 0 0 0
2 0 0 0
0 2 0 0
2 2 0 0
4MESH
2 2
0 0 0 0
2 0 0 0
0 2 0 0
2 2 0 1
