name: table-bump
description: "Exp 1 table: a 0.300 x 0.300 m block, top face at z = 0.050 m, with one smooth raised-cosine bump h*(1+cos(pi*r/R))/2 of height h = 0.010 m and radius R = 0.015 m (0.030 m wide), centred at (x, y) = (0.060, -0.040) m from the centre of the top. Triangles of about 2.5 mm over the bump, growing to 15.0 mm far from it."
units: m
mesh: table-bump.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: table-bump.exposed.ply
    description: the surface without the 892 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
  top:
    mesh: table-bump.top.ply
    description: the top face of the table, bump included
bump:
  center: [0.06, -0.04, 0.05]
  radius: 0.015
  height: 0.01
  plane_normal: [0, 0, 1]
