robot:
  hand: ../robots/allegro.urdf
object:
  mesh: ../objects/cup1.ply
controller:
  name: active
exploration:
  strategy: next-best-touch
  region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}
  budget_s: 10
  parameters: {arm_speed_m_s: 0.1}
  touch: {press_m: 0.02, stroke_m: 0.1, candidates: 8, max_draws: 20, max_tilt_rad: 0.4}
