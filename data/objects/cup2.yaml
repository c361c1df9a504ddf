name: cup2
description: Exp 2 tapered cup, wider at the rim. Inner diameter 0.158 m at the rim, 0.120 m at the bottom; depth 0.110 m from the rim top (z = 0.118 m) to the inner bottom (z = 0.008 m); wall 0.005 m (horizontal), rim rounded as a half circle of that diameter; solid base 0.008 m thick. Axis along z.
units: m
mesh: cup2.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: cup2.exposed.ply
    description: the surface without the 128 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
  inside:
    mesh: cup2.inside.ply
    description: inner wall and inner bottom (not the rim top, not the outside)
