# Exp 2 (the thesis, §4.4.1): the hand enters cup4 vertically along its axis, turns
# about the axis, and leaves. The arm is position-controlled (a stiff palm
# impedance along the references); choose the hand's controller with
# `palpate explore --controller active|low-compliance|high-compliance`.
# The hand first enters until its fingertips are 2–3 cm below the rim
# (the second reference), then descends until every non-thumb finger
# touches (or to the depth of the third), turns slowly (0.1 rad/s: 90° in
# 16 s) and lifts from there. Without the first stage the spread fingertips
# touch the rim's top and the hand stops with every contact on the rim. The
# active controller's joint-limit margins are its defaults (docs/NOTES.md,
# "Scenes").
name: exp2-cup4
robot:
  arm: ../robots/lwr.urdf
  hand: ../robots/allegro.urdf
  mount_link: lwr_link_7
  base: {xyz: [-0.6, 0, 0.5]}
initial_posture:
  lwr_a1: 0.0
  lwr_a2: -0.6
  lwr_a4: 1.4
  lwr_a6: 0.6
  index_joint_1: 0.25
  index_joint_2: 0.25
  index_joint_3: 0.25
  middle_joint_1: 0.25
  middle_joint_2: 0.25
  middle_joint_3: 0.25
  ring_joint_1: 0.25
  ring_joint_2: 0.25
  ring_joint_3: 0.25
  thumb_joint_0: 0.3
  thumb_joint_1: 0.0
  thumb_joint_2: 0.0
  thumb_joint_3: 0.0
# The finger row closed to enter an opening narrower than it is at rest (the
# planners' plunges, exploration.plunge_posture): index and ring turned toward
# the middle finger, all three a little bent, as in the everyday-cup scenes.
hand_postures:
  closed_row: {index_joint_0: -0.45, ring_joint_0: 0.45,
    index_joint_1: 0.3, index_joint_2: 0.3, index_joint_3: 0.3,
    middle_joint_1: 0.1, middle_joint_2: 0.1, middle_joint_3: 0.1,
    ring_joint_1: 0.3, ring_joint_2: 0.3, ring_joint_3: 0.3}
object:
  mesh: ../objects/cup4.ply
  pose: {xyz: [0, 0, 0]}
sensor:
  # Taxels 4 mm apart on every face: fingers touch with sides and backs too (docs/NOTES.md).
  taxel_pitch_m: 0.004
  taxel_faces: all
controller:
  name: active
  parameters: {arm_held: 1, arm_stiffness_N_m: 3000, arm_damping_N_s_m: 300, arm_rotational_stiffness_N_m_rad: 200, arm_rotational_damping_N_m_s_rad: 15,
    arm_angular_speed_rad_s: 0.1}
references:
  - {xyz: [-0.012, 0, 0.30], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.205], rpy: [3.14159265, 0, 0]}
  - {xyz: [-0.012, 0, 0.18], rpy: [3.14159265, 0, 0], until_touching: [index_link_0, middle_link_0, ring_link_0]}
  - {xyz: [0, -0.012, 0.18], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0, -0.012, 0.30], rpy: [3.14159265, 0, 1.5707963]}
# For `palpate explore --strategy random|next-best-touch` (data/sweeps/autonomous.yaml):
# the box known to hold the cup's opening (0.15 m) down to its inner bottom, the budget, the
# planner's arm, held stiff and faster than the references' strokes, and the
# posture in which its plunges enter the opening.
exploration:
  strategy: fixed
  region: {center: [0, 0, 0.065], size: [0.15, 0.15, 0.115]}
  budget_s: 120
  parameters: {arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 15,
    reference_settle_timeout_s: 2}
  plunge_posture: closed_row
duration_s: 30
seed: 1
# Smooth cup and skin (a contact's coefficient is 0.4 × 0.4): with more
# friction, tips stick to the wall and the other links cannot follow.
friction: 0.4
