robot:
  hand: ../robots/allegro.urdf
object:
  mesh: ../objects/cup1.ply
controller:
  name: active
duration_s: 1
