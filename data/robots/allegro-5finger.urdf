<?xml version="1.0"?>
<!-- palpate robot model: Hand 2 of the thesis: the Allegro-like hand with a fourth finger (4 fingers and a thumb, 20 DOF).
     The little finger is the same 4-joint module as the others, continuing the row on the ring side
     at y = -0.087 m (the 43.5 mm finger pitch) rolled 10° outward (the ring is rolled 5°). The palm
     box is widened to y in [-0.100, 0.0565] and its mass scaled with its width.
     Written for palpate from the robots' public kinematic and dynamic parameters (Allegro Hand v4, right):
     link lengths, finger-base poses, joint limits and link masses of the Wonik/SimLab
     descriptions; effort 0.7 N·m and velocity 7 rad/s on every joint; damping 0.015 N·m·s/rad
     as in Drake; no joint friction (the published 10 N·m values are unphysical next to a
     0.7 N·m actuator).
     Mass: 1.254 kg, the sum of the published per-link masses (the whole hand is quoted at
     about 1.1 kg; the per-link figures were kept rather than spreading the difference by guess).
     Inertias: solid boxes (spheres for the tips) about each link's geometric centre, which is
     also its centre of mass; the published tensors put the COM on the joint axis with
     implausible values.
     Collision: the published boxes; fingertips are spheres r = 0.012 m on fixed tip links.
     hand_root is the wrist mount face, 0.095 m below the palm frame along palm z: mount it on
     the arm's flange. -->
<robot name="allegro_5finger">
  <!-- palpate extension (urdfdom ignores it): every link carries tactile skin. -->
  <palpate tactile="all"/>
  <!-- The mount face at the wrist; massless frame. -->
  <link name="hand_root">
  </link>
  <!-- Palm frame: origin on the knuckle line, +z along the fingers, +y toward the index, +x the palm normal (palmar side). -->
  <link name="palm">
    <inertial>
      <origin xyz="-0.0093 -0.02175 -0.0475"/>
      <mass value="0.5753106"/>
      <inertia ixx="1.6069e-03" ixy="0" ixz="0" iyy="5.1249e-04" iyz="0" izz="1.2540e-03"/>
    </inertial>
    <collision>
      <origin xyz="-0.0093 -0.02175 -0.0475"/>
      <geometry><box size="0.0408 0.1565 0.095"/></geometry>
    </collision>
  </link>
  <joint name="hand_root_to_palm" type="fixed">
    <parent link="hand_root"/>
    <child link="palm"/>
    <origin xyz="0 0 0.095"/>
  </joint>
  <link name="index_link_0">
    <inertial>
      <origin xyz="0 0 0.0082"/>
      <mass value="0.0119"/>
      <inertia ixx="1.0167e-06" ixy="0" ixz="0" iyy="6.4768e-07" iyz="0" izz="1.1309e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="index_link_0"/>
    <origin xyz="0 0.0435 -0.001542" rpy="-0.0872665 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_link_1">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_1" type="revolute">
    <parent link="index_link_0"/>
    <child link="index_link_1"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_link_2">
    <inertial>
      <origin xyz="0 0 0.0192"/>
      <mass value="0.0355"/>
      <inertia ixx="6.5995e-06" ixy="0" ixz="0" iyy="5.4987e-06" iyz="0" izz="3.3737e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_2" type="revolute">
    <parent link="index_link_1"/>
    <child link="index_link_2"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_link_3">
    <inertial>
      <origin xyz="0 0 0.01335"/>
      <mass value="0.0096"/>
      <inertia ixx="1.1753e-06" ixy="0" ixz="0" iyy="8.7764e-07" iyz="0" izz="9.1233e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.01335"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <joint name="index_joint_3" type="revolute">
    <parent link="index_link_2"/>
    <child link="index_link_3"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="index_tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.6768e-07" ixy="0" ixz="0" iyy="9.6768e-07" iyz="0" izz="9.6768e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_link_3"/>
    <child link="index_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="middle_link_0">
    <inertial>
      <origin xyz="0 0 0.0082"/>
      <mass value="0.0119"/>
      <inertia ixx="1.0167e-06" ixy="0" ixz="0" iyy="6.4768e-07" iyz="0" izz="1.1309e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="middle_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="middle_link_0"/>
    <origin xyz="0 0 0.0007"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="middle_link_1">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="middle_joint_1" type="revolute">
    <parent link="middle_link_0"/>
    <child link="middle_link_1"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="middle_link_2">
    <inertial>
      <origin xyz="0 0 0.0192"/>
      <mass value="0.0355"/>
      <inertia ixx="6.5995e-06" ixy="0" ixz="0" iyy="5.4987e-06" iyz="0" izz="3.3737e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="middle_joint_2" type="revolute">
    <parent link="middle_link_1"/>
    <child link="middle_link_2"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="middle_link_3">
    <inertial>
      <origin xyz="0 0 0.01335"/>
      <mass value="0.0096"/>
      <inertia ixx="1.1753e-06" ixy="0" ixz="0" iyy="8.7764e-07" iyz="0" izz="9.1233e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.01335"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <joint name="middle_joint_3" type="revolute">
    <parent link="middle_link_2"/>
    <child link="middle_link_3"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="middle_tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.6768e-07" ixy="0" ixz="0" iyy="9.6768e-07" iyz="0" izz="9.6768e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_link_3"/>
    <child link="middle_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="ring_link_0">
    <inertial>
      <origin xyz="0 0 0.0082"/>
      <mass value="0.0119"/>
      <inertia ixx="1.0167e-06" ixy="0" ixz="0" iyy="6.4768e-07" iyz="0" izz="1.1309e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="ring_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="ring_link_0"/>
    <origin xyz="0 -0.0435 -0.001542" rpy="0.0872665 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="ring_link_1">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="ring_joint_1" type="revolute">
    <parent link="ring_link_0"/>
    <child link="ring_link_1"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="ring_link_2">
    <inertial>
      <origin xyz="0 0 0.0192"/>
      <mass value="0.0355"/>
      <inertia ixx="6.5995e-06" ixy="0" ixz="0" iyy="5.4987e-06" iyz="0" izz="3.3737e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="ring_joint_2" type="revolute">
    <parent link="ring_link_1"/>
    <child link="ring_link_2"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="ring_link_3">
    <inertial>
      <origin xyz="0 0 0.01335"/>
      <mass value="0.0096"/>
      <inertia ixx="1.1753e-06" ixy="0" ixz="0" iyy="8.7764e-07" iyz="0" izz="9.1233e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.01335"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <joint name="ring_joint_3" type="revolute">
    <parent link="ring_link_2"/>
    <child link="ring_link_3"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="ring_tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.6768e-07" ixy="0" ixz="0" iyy="9.6768e-07" iyz="0" izz="9.6768e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_link_3"/>
    <child link="ring_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="little_link_0">
    <inertial>
      <origin xyz="0 0 0.0082"/>
      <mass value="0.0119"/>
      <inertia ixx="1.0167e-06" ixy="0" ixz="0" iyy="6.4768e-07" iyz="0" izz="1.1309e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="little_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="little_link_0"/>
    <origin xyz="0 -0.087 -0.001542" rpy="0.174533 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="little_link_1">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="little_joint_1" type="revolute">
    <parent link="little_link_0"/>
    <child link="little_link_1"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="little_link_2">
    <inertial>
      <origin xyz="0 0 0.0192"/>
      <mass value="0.0355"/>
      <inertia ixx="6.5995e-06" ixy="0" ixz="0" iyy="5.4987e-06" iyz="0" izz="3.3737e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="little_joint_2" type="revolute">
    <parent link="little_link_1"/>
    <child link="little_link_2"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="little_link_3">
    <inertial>
      <origin xyz="0 0 0.01335"/>
      <mass value="0.0096"/>
      <inertia ixx="1.1753e-06" ixy="0" ixz="0" iyy="8.7764e-07" iyz="0" izz="9.1233e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.01335"/>
      <geometry><box size="0.0196 0.0275 0.0267"/></geometry>
    </collision>
  </link>
  <joint name="little_joint_3" type="revolute">
    <parent link="little_link_2"/>
    <child link="little_link_3"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="little_tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.6768e-07" ixy="0" ixz="0" iyy="9.6768e-07" iyz="0" izz="9.6768e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_link_3"/>
    <child link="little_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="thumb_link_0">
    <inertial>
      <origin xyz="-0.0179 0.009 0.0145"/>
      <mass value="0.0176"/>
      <inertia ixx="4.7318e-06" ixy="0" ixz="0" iyy="4.9161e-06" iyz="0" izz="3.5752e-06"/>
    </inertial>
    <collision>
      <origin xyz="-0.0179 0.009 0.0145"/>
      <geometry><box size="0.0358 0.034 0.0455"/></geometry>
    </collision>
  </link>
  <joint name="thumb_joint_0" type="revolute">
    <parent link="palm"/>
    <child link="thumb_link_0"/>
    <origin xyz="-0.0182 0.019333 -0.045987" rpy="0 -1.658063 -1.570796"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.263" upper="1.396" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="thumb_link_1">
    <inertial>
      <origin xyz="0 0 0.00885"/>
      <mass value="0.0119"/>
      <inertia ixx="1.0606e-06" ixy="0" ixz="0" iyy="6.9164e-07" iyz="0" izz="1.1309e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.00885"/>
      <geometry><box size="0.0196 0.0275 0.0177"/></geometry>
    </collision>
  </link>
  <joint name="thumb_joint_1" type="revolute">
    <parent link="thumb_link_0"/>
    <child link="thumb_link_1"/>
    <origin xyz="-0.027 0.005 0.0399"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.105" upper="1.163" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="thumb_link_2">
    <inertial>
      <origin xyz="0 0 0.0257"/>
      <mass value="0.038"/>
      <inertia ixx="1.0761e-05" ixy="0" ixz="0" iyy="9.5827e-06" iyz="0" izz="3.6113e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0257"/>
      <geometry><box size="0.0196 0.0275 0.0514"/></geometry>
    </collision>
  </link>
  <joint name="thumb_joint_2" type="revolute">
    <parent link="thumb_link_1"/>
    <child link="thumb_link_2"/>
    <origin xyz="0 0 0.0177"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.189" upper="1.644" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="thumb_link_3">
    <inertial>
      <origin xyz="0 0 0.02115"/>
      <mass value="0.0388"/>
      <inertia ixx="8.2306e-06" ixy="0" ixz="0" iyy="7.0275e-06" iyz="0" izz="3.6873e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.02115"/>
      <geometry><box size="0.0196 0.0275 0.0423"/></geometry>
    </collision>
  </link>
  <joint name="thumb_joint_3" type="revolute">
    <parent link="thumb_link_2"/>
    <child link="thumb_link_3"/>
    <origin xyz="0 0 0.0514"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.162" upper="1.719" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
  <link name="thumb_tip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.0168"/>
      <inertia ixx="9.6768e-07" ixy="0" ixz="0" iyy="9.6768e-07" iyz="0" izz="9.6768e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_link_3"/>
    <child link="thumb_tip"/>
    <origin xyz="0 0 0.0423"/>
  </joint>
</robot>
