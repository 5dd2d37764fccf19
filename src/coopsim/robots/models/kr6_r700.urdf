<?xml version="1.0"?>
<!-- A KUKA KR 6 R700 sixx-class arm written by the coopsim project from published data, no vendor meshes (cylinders as geometry). OPW parameters (Brandstoetter et al. 2014, as ROS-Industrial's opw_kinematics publishes them): a1 0.025, a2 -0.035, b 0, c1 0.400, c2 0.315, c3 0.365, c4 0.080 m, offsets 0 -90 0 0 0 0 deg, signs -1 1 1 -1 1 -1. Joint ranges and speeds: KUKA KR AGILUS sixx datasheet (A1 +-170, A2 -190/+45, A3 -120/+156, A4 +-185, A5 +-120, A6 +-350 deg; 360 300 360 381 388 615 deg/s). ASSUMED: link masses (about 50 kg in all with the base) and inertias (cylinders); no torque limits (not published). -->
<robot name="kr6_r700">
  <link name="base_link"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0.0125 0 0.2" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.179826" ixy="0" ixz="0" iyy="0.179826" iyz="0" izz="0.0384"/>
    </inertial>
    <visual>
      <origin xyz="0.0125 0 0.2" rpy="-0.06241880999595735 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.08" length="0.40078048854703496"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.0125 0 0.2" rpy="-0.06241880999595735 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.08" length="0.40078048854703496"/>
      </geometry>
    </collision>
  </link>
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.1575" rpy="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.08251975000000002" ixy="0" ixz="0" iyy="0.08251975000000002" iyz="0" izz="0.0162"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1575" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.06" length="0.315"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1575" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.06" length="0.315"/>
      </geometry>
    </collision>
  </link>
  <link name="link_3">
    <inertial>
      <origin xyz="-0.0175 0 0.1825" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.070976" ixy="0" ixz="0" iyy="0.070976" iyz="0" izz="0.0075000000000000015"/>
    </inertial>
    <visual>
      <origin xyz="-0.0175 0 0.1825" rpy="0.09559811866384038 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.05" length="0.36667424234598206"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.0175 0 0.1825" rpy="0.09559811866384038 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.05" length="0.36667424234598206"/>
      </geometry>
    </collision>
  </link>
  <link name="link_4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.001266625" ixy="0" ixz="0" iyy="0.001266625" iyz="0" izz="0.0025312499999999996"/>
    </inertial>
  </link>
  <link name="link_5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000601" ixy="0" ixz="0" iyy="0.000601" iyz="0" izz="0.0012"/>
    </inertial>
  </link>
  <link name="link_6">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000252875" ixy="0" ixz="0" iyy="0.000252875" iyz="0" izz="0.00018375000000000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 -1.5707963267948966"/>
      <geometry>
        <cylinder radius="0.035" length="0.08"/>
      </geometry>
    </collision>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1.0"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" velocity="6.283185307179586" effort="0"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.025 0 0.4" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-3.3161255787892263" upper="0.7853981633974483" velocity="5.235987755982989" effort="0"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 0.315" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-2.0943951023931953" upper="2.722713633111154" velocity="6.283185307179586" effort="0"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="-0.035 0 0.365" rpy="0 0 0"/>
    <axis xyz="0 0 -1.0"/>
    <limit lower="-3.2288591161895095" upper="3.2288591161895095" velocity="6.649704450098396" effort="0"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" velocity="6.771877497737998" effort="0"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1.0"/>
    <limit lower="-6.1086523819801535" upper="6.1086523819801535" velocity="10.733774899765127" effort="0"/>
  </joint>
  <link name="tool0"/>
  <joint name="joint_6-tool0" type="fixed">
    <parent link="link_6"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
</robot>
