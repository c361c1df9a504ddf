name: cup-080
description: Exp 2 straight cylindrical cup. Inner diameter 0.080 m at the rim; depth 0.085 m from the rim top (z = 0.093 m) to the inner bottom (z = 0.008 m); wall 0.006 m (horizontal), rim rounded as a half circle of that diameter; solid base 0.008 m thick. Axis along z.
units: m
mesh: cup-080.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: cup-080.exposed.ply
    description: the surface without the 128 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
  inside:
    mesh: cup-080.inside.ply
    description: inner wall and inner bottom (not the rim top, not the outside)
