<?xml version="1.0"?>
<!--
  arm6: 6-DoF industrial arm (UR5-class reach, ~0.86 m shoulder to flange) with a
  parallel-jaw gripper. Zero configuration points the arm straight up (+z).
  Joint axes: joint1 z (base yaw), joint2 y (shoulder), joint3 y (elbow),
  joint4 z (forearm roll), joint5 y (wrist bend), joint6 z (flange roll).
  The tool axis is +z of wrist3_link / gripper_base / tcp.
  Fingers: finger_left_joint moves +x, finger_right_joint moves -x; q is the
  opening of each finger (0 = closed, pads touching at x = 0; 0.04 = 0.08 m gap).
  Collision geometry of links under a prismatic joint is treated as a finger pad
  by the MJCF converter.
-->
<robot name="arm6">
  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0063" ixy="0" ixz="0" iyy="0.0063" iyz="0" izz="0.0072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.09"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.09"/></geometry>
    </collision>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="150" velocity="2.0"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.00777" ixy="0" ixz="0" iyy="0.00777" iyz="0" izz="0.00666"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="150" velocity="2.0"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>

  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0558" ixy="0" ixz="0" iyy="0.0558" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.40"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.40"/></geometry>
    </collision>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.8" upper="2.8" effort="150" velocity="2.5"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>

  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.00768" ixy="0" ixz="0" iyy="0.00768" iyz="0" izz="0.00202"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.20"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.20"/></geometry>
    </collision>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist1_link"/>
    <origin xyz="0 0 0.20" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="28" velocity="3.0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>

  <link name="wrist1_link">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00341" ixy="0" ixz="0" iyy="0.00341" iyz="0" izz="0.0012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.15"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="wrist1_link"/>
    <child link="wrist2_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="28" velocity="3.0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>

  <link name="wrist2_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00112" ixy="0" ixz="0" iyy="0.00112" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="wrist2_link"/>
    <child link="wrist3_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="28" velocity="3.0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>

  <link name="wrist3_link">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000475" ixy="0" ixz="0" iyy="0.000475" iyz="0" izz="0.0008"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.03"/></geometry>
    </collision>
  </link>

  <joint name="gripper_mount" type="fixed">
    <parent link="wrist3_link"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>

  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.000342" ixy="0" ixz="0" iyy="0.00133" iyz="0" izz="0.00141"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.12 0.05 0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.12 0.05 0.04"/></geometry>
    </collision>
  </link>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="forearm_link"/>
    <child link="finger_left_link"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.2"/>
    <dynamics damping="20" friction="0"/>
  </joint>

  <link name="finger_left_link">
    <inertial>
      <origin xyz="0.005 0 0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.33e-05" ixy="0" ixz="0" iyy="3.08e-05" iyz="0" izz="4.17e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.005 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_left_pad">
      <origin xyz="0.005 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_base"/>
    <child link="finger_right_link"/>
    <origin xyz="0 0 0.04" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.04" effort="40" velocity="0.2"/>
    <dynamics damping="20" friction="0"/>
  </joint>

  <link name="finger_right_link">
    <inertial>
      <origin xyz="-0.005 0 0.03" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.33e-05" ixy="0" ixz="0" iyy="3.08e-05" iyz="0" izz="4.17e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.005 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision name="finger_right_pad">
      <origin xyz="-0.005 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.01 0.02 0.06"/></geometry>
    </collision>
  </link>

  <!-- tool centre point: midway between the fingertips, on the tool axis -->
  <joint name="tcp_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
  </joint>

  <link name="tcp">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
</robot>
