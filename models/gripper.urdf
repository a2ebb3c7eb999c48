<?xml version="1.0"?>
<!--
  The workcell's parallel-jaw gripper, for arms imported with "gripper: workcell".
  Its root link gripper_base is attached at the arm's tool frame (moved by the
  tcp offset); the tool axis is its +z. Geometry and masses are those of the
  gripper of arm6.urdf: finger_left_joint moves +x, finger_right_joint moves -x,
  q is the opening of each finger (0 = closed, 0.04 = 0.08 m gap), and the link
  tcp is the tool centre point between the fingertips.
-->
<robot name="workcell_gripper">
  <material name="grey"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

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
    <parent link="gripper_base"/>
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
