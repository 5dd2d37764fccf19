<?xml version="1.0"?>
<!-- A small three-joint arm with every collision shape kind (box, cylinder, sphere,
     mesh) and its limits, inertials and a fixed tool link: a cheap seed for URDF cases
     (its mesh, cube.stl, is written by the fuzzer next to each case). -->
<robot name="small_arm">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" velocity="2.0" effort="50"/>
    <dynamics damping="0.1" friction="0.2"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0 0 0.15" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/></inertial>
    <collision><origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.3"/></geometry></collision>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.3" rpy="0 1.5707963 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2.0" effort="40"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><mesh filename="cube.stl" scale="0.1 0.05 0.05"/></geometry></visual>
    <collision><origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="cube.stl" scale="0.2 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="j3" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" velocity="0.5" effort="100"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.02 0 0" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l3"/><child link="tool"/><origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
