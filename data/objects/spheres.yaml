name: spheres
description: "Exp 1 shape: the union of 5 overlapping spheres of different radii, one non-convex surface. Spheres (centre x, y, z; radius), m: (0.000, 0.000, 0.080; 0.080); (0.095, 0.020, 0.070; 0.055); (-0.055, 0.075, 0.105; 0.050); (0.020, -0.060, 0.150; 0.045); (-0.070, -0.055, 0.055; 0.035). Triangles of about 3.5 mm."
units: m
mesh: spheres.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: spheres.exposed.ply
    description: "the whole surface: no face lies on the ground (the object stands on a point or an edge)"
