name: tetra
units: mm
mesh: tetra.ply
