<?xml version="1.0"?>
<robot name="finger">
  <palpate tactile="all"/>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="1"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
  <link name="frame"/>
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="frame"/>
    <origin xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
</robot>
