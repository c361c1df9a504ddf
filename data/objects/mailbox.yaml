name: mailbox
description: "Exp 3 mailbox: body 0.450 m long (x) and 0.170 m wide (y), flat walls up to z = 0.135 m under a half-cylinder roof of radius 0.085 m (top at z = 0.220 m); a raised flag on the +y side near the back (-x end): a vertical arm 0.015 x 0.004 m held 0.012 m off the wall by a pivot block at z = 0.090 m, carrying a plate 0.070 m (x) x 0.050 m (z) pointing to +x, top at z = 0.270 m. Sharp edges throughout."
units: m
mesh: mailbox.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: mailbox.exposed.ply
    description: the surface without the 8448 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
