# Exp 2's protocol (the thesis, section 4.4.1) on a straight mug of 0.100 m inside, with a handle, found by touch:
# the hand descends over the cup until anything touches (the rim, for every cup
# the row does not clear), so the later references are heights relative to the
# palm at that touch, whatever the cup's height. The hand then lifts 2 cm,
# closes its finger row, enters 5 cm below the touch, opens the row against the
# wall (until every finger touches, at most 3 s), turns a quarter turn about the
# cup's axis and closes the row again to lift out (open, a finger caught on the
# rim on the way up).
name: exp2-mug-100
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
# The finger row closed to enter an opening narrower than it is at rest:
# index and ring turned toward the middle finger, all three a little bent.
hand_postures:
  closed_row: {index_joint_0: -0.45, ring_joint_0: 0.45,
    index_joint_1: 0.3, index_joint_2: 0.3, index_joint_3: 0.3,
    middle_joint_1: 0.1, middle_joint_2: 0.1, middle_joint_3: 0.1,
    ring_joint_1: 0.3, ring_joint_2: 0.3, ring_joint_3: 0.3}
object:
  mesh: ../objects/mug-100.ply
  pose: {xyz: [0, 0, 0]}
  # Each run sets the cup down anew: 5 mm and 2 degrees (standard deviations), from the seed.
  placement_noise: {xy_m: 0.005, yaw_rad: 0.035}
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
  # Down until the first touch; the later heights are relative to the palm there.
  - {xyz: [-0.012, 0, 0.0], rpy: [3.14159265, 0, 0], until_touching: [palm]}
  - {xyz: [-0.012, 0, 0.02], rpy: [3.14159265, 0, 0], hand_posture: closed_row, wait_s: 1.0}
  - {xyz: [-0.012, 0, -0.05], rpy: [3.14159265, 0, 0], hand_posture: closed_row}
  - {xyz: [-0.012, 0, -0.05], rpy: [3.14159265, 0, 0], wait_s: 3, until_touching: [index_link_0, middle_link_0, ring_link_0]}
  - {xyz: [0, -0.012, -0.05], rpy: [3.14159265, 0, 1.5707963]}
  - {xyz: [0, -0.012, 0.15], rpy: [3.14159265, 0, 1.5707963], hand_posture: closed_row}
# For `palpate explore --strategy random|next-best-touch` (data/sweeps/autonomous.yaml):
# a box 1 cm wider than the mug (its handle included) and as high, the budget, the planner's arm, held
# stiff and faster than the references' strokes, and the posture in which its
# plunges enter the opening.
exploration:
  strategy: fixed
  region: {center: [0.03, 0, 0.057], size: [0.192, 0.132, 0.103]}
  budget_s: 120
  parameters: {arm_speed_m_s: 0.2, arm_angular_speed_rad_s: 1.0, reference_timeout_s: 15,
    reference_settle_timeout_s: 2}
  plunge_posture: closed_row
duration_s: 30
seed: 1
# Smooth cup and skin (a contact's coefficient is 0.4 x 0.4): with more
# friction, tips stick to the wall and the other links cannot follow.
friction: 0.4
