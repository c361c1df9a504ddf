name: vacuum-robot
description: "Exp 3 vacuum-cleaning robot (iRobot-Create-like): a disk 0.340 m in diameter and 0.090 m tall, top edge rounded with radius 0.015 m, with the concave box-shaped pocket of its removed dust holder at the back (-x): 0.120 m wide (y), reaching 0.080 m in from the back rim (to x = -0.090 m), 0.050 m deep, open at the top and at the back."
units: m
mesh: vacuum-robot.ply
frame: z up, origin at the centre of the base on the ground plane (z = 0 is the lowest point), metres
regions:
  exposed:
    mesh: vacuum-robot.exposed.ply
    description: the surface without the 9552 faces it stands on (every corner within 1 micrometre of z = 0, normal pointing down)
