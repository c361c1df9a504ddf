name: plunge
robot:
  hand: ../robots/allegro.urdf
hand_postures:
  closed_row: {index_joint_0: -0.45, ring_joint_0: 0.45, middle_joint_1: 0.1}
object:
  mesh: ../objects/cup1.ply
controller:
  name: active
exploration:
  strategy: next-best-touch
  region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}
  budget_s: 10
  parameters: {arm_speed_m_s: 0.1, reference_settle_timeout_s: 2}
  plunge_posture: closed_row
  touch: {plunge_fraction: 0.5, plunge_open_s: 1}
