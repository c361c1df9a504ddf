name: tetra
units: m
mesh: tetra.ply
bump: {center: [0, 0, 0], radius: 0.01, height: 0.01, plane_normal: [0, 0, 2]}
