name: tetra
description: a tetrahedron
units: m
mesh: tetra.ply
frame: z up
regions:
  base:
    mesh: tetra.base.ply
    description: the base face
bump:
  center: [0.02, 0.02, 0]
  radius: 0.01
  height: 0.005
  plane_normal: [0, 0, 1]
