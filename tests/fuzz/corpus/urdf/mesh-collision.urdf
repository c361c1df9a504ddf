<?xml version="1.0"?>
<robot name="finger">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.1"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><mesh filename="tetra.ply"/></geometry>
    </collision>
  </link>
  <link name="moved">
    <inertial>
      <origin xyz="0 0 0.027"/>
      <mass value="0.065"/>
      <inertia ixx="1.9891e-05" ixy="0" ixz="0" iyy="1.7876e-05" iyz="0" izz="6.1772e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><mesh filename="file://tetra.ply" scale="1 1 2"/></geometry>
    </collision>
  </link>
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="moved"/>
    <origin xyz="0 0 0.0164" rpy="-0.0872665 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0.7" velocity="7"/>
    <dynamics damping="0.015" friction="0"/>
  </joint>
</robot>
