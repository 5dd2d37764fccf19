<?xml version="1.0"?>
<!-- A UR5e-class arm written by the coopsim project from Universal Robots' published
     kinematic and dynamic data (no vendor meshes; cylinders as geometry):
     - standard DH table: "DH parameters for calculations of kinematics and dynamics"
       (Universal Robots support article): a = 0 -0.425 -0.3922 0 0 0 m,
       d = 0.1625 0 0 0.1333 0.0997 0.0996 m, alpha = 90 0 0 90 -90 0 deg;
     - link masses 3.761 8.058 2.846 1.370 1.300 0.365 kg (ur_description's UR5e) and
       centres of mass in the DH link frames (the same support article);
     - joint limits +-360 deg (elbow +-180 deg, as Universal Robots advise), speed
       180 deg/s, torque 150 N m (base, shoulder, elbow) and 28 N m (wrists): datasheet;
     - ASSUMED: link inertias (solid cylinders of the drawn radius along each link).
     Link i's frame is DH frame i-1 turned by joint i; tool0 is DH frame 6 (the flange). -->
<robot name="ur5e">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 -0.0019300000000000016 0.13689" rpy="1.5707963267948966 0 0"/>
      <mass value="3.761"/>
      <inertia ixx="0.012340781249999997" ixy="0" ixz="0" iyy="0.012340781249999997" iyz="0" izz="0.0105778125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.08125" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.075" length="0.1625"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.08125" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.075" length="0.1625"/>
      </geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.058"/>
      <inertia ixx="0.017022525" ixy="0" ixz="0" iyy="0.12980094999999997" iyz="0" izz="0.12980094999999997"/>
    </inertial>
    <visual>
      <origin xyz="-0.2125 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.065" length="0.425"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.2125 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.065" length="0.425"/>
      </geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="-0.2422 0 0.0265" rpy="0 0 0"/>
      <mass value="2.846"/>
      <inertia ixx="0.0035575000000000003" ixy="0" ixz="0" iyy="0.03822272866666667" iyz="0" izz="0.03822272866666667"/>
    </inertial>
    <visual>
      <origin xyz="-0.1961 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.3922"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.1961 0 0" rpy="0 -1.5707963267948966 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.3922"/>
      </geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 -0.01634 0.1315" rpy="1.5707963267948966 0 0"/>
      <mass value="1.37"/>
      <inertia ixx="0.0023375625000000002" ixy="0" ixz="0" iyy="0.0023375625000000002" iyz="0" izz="0.0013871250000000001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06665" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.045" length="0.1333"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.06665" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.045" length="0.1333"/>
      </geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0.01634 0.0979" rpy="-1.5707963267948966 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.002218125" ixy="0" ixz="0" iyy="0.002218125" iyz="0" izz="0.00131625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04985" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.045" length="0.0997"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04985" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.045" length="0.0997"/>
      </geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.098441" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00022204166666666664" ixy="0" ixz="0" iyy="0.00022204166666666664" iyz="0" izz="0.000292"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0498" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.04" length="0.0996"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0498" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.04" length="0.0996"/>
      </geometry>
    </collision>
  </link>
  <link name="tool0"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150.0"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150.0"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150.0"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1.0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28.0"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
</robot>
