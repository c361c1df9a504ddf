name: mug-100
description: "Exp 2 straight cylindrical cup. Inner diameter 0.100 m at the rim; depth 0.095 m from the rim top (z = 0.103 m) to the inner bottom (z = 0.008 m); wall 0.006 m (horizontal), rim rounded as a half circle of that diameter; solid base 0.008 m thick. Axis along z. Handle on the +x side: a ring of 0.055 m in the xz plane, 0.010 m thick, fused with the outer wall at mid-height."
units: m
mesh: mug-100.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: mug-100.exposed.ply
    description: the surface without the 128 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
  inside:
    mesh: mug-100.inside.ply
    description: inner wall and inner bottom (not the rim top, not the outside)
