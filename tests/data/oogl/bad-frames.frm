FRAMES
2
4MESH
2 2
0 0 0 0
1 0 0 0
0 1 0 0
1 1 0 0
square.skel
