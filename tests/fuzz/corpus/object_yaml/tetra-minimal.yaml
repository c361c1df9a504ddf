name: tetra
units: m
mesh: tetra.ply
