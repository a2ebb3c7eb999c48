<?xml version="1.0"?>
<!--
  arm7: 7-DoF redundant arm of the workcell project's own design (Panda/iiwa class:
  0.32 m base to shoulder, 0.36 m shoulder to elbow, 0.34 m elbow to wrist, 0.10 m
  wrist to flange, so 0.80 m shoulder to flange; 18.7 kg). Primitive shapes only.
  It has no gripper of its own: jobs give it "gripper: workcell" with tool "flange".
  Zero configuration points the arm straight up (+z); every link frame sits on its
  joint, so the zero pose stacks the joints along z.
  Links: base_link, shoulder_link, upper_arm_link, upper_arm_roll_link, forearm_link,
  forearm_roll_link, wrist_link, flange_link, then the tool frame flange.
  Joint axes: joint1 z (base yaw), joint2 y (shoulder pitch), joint3 z (upper-arm
  roll), joint4 y (elbow), joint5 z (forearm roll), joint6 y (wrist pitch), joint7 z
  (flange roll). Shoulder and wrist pitch turn through +-2.0 rad, the elbow through
  +-2.6 rad (it folds back far, for points close to the base), rolls through +-2.9 rad
  (joint7 +-3.05 rad).
  The link flange (massless, fixed to flange_link) is the tool frame: its +z is the
  tool axis, out of the flange face, 1.12 m above the base at the zero pose.
-->
<robot name="arm7">
  <material name="white"><color rgba="0.9 0.9 0.88 1"/></material>
  <material name="blue"><color rgba="0.15 0.35 0.65 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.008958" ixy="0" ixz="0" iyy="0.008958" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="180" velocity="1.7"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="3.6"/>
      <inertia ixx="0.01832" ixy="0" ixz="0" iyy="0.01832" iyz="0" izz="0.007605"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.22"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.22" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.065" length="0.143"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.22"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.22" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.065" length="0.143"/></geometry>
    </collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="180" velocity="1.7"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0.01152" ixy="0" ixz="0" iyy="0.01152" iyz="0" izz="0.00576"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.18"/></geometry>
    </collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="upper_arm_roll_link"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="110" velocity="1.9"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="upper_arm_roll_link">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.6"/>
      <inertia ixx="0.008986" ixy="0" ixz="0" iyy="0.008986" iyz="0" izz="0.003933"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
      <material name="blue"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.18" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.121"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.18"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.18" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.055" length="0.121"/></geometry>
    </collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="upper_arm_roll_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="110" velocity="2.2"/>
    <dynamics damping="1.0" friction="0"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.006962" ixy="0" ixz="0" iyy="0.006962" iyz="0" izz="0.003328"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.17"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="forearm_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0 0 0.17" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="40" velocity="2.6"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="forearm_roll_link">
    <inertial>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.004853" ixy="0" ixz="0" iyy="0.004853" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.17"/></geometry>
      <material name="blue"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.17" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
      <material name="blue"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.17"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.17" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.05" length="0.11"/></geometry>
    </collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.17" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="40" velocity="3.0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="wrist_link">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.001006" ixy="0" ixz="0" iyy="0.001006" iyz="0" izz="0.001114"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="wrist_link"/>
    <child link="flange_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05" upper="3.05" effort="40" velocity="3.0"/>
    <dynamics damping="0.5" friction="0"/>
  </joint>
  <link name="flange_link">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00019" ixy="0" ixz="0" iyy="0.00019" iyz="0" izz="0.00032"/>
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
  <!-- the tool frame on the flange face: no mass, merged into flange_link by the importer -->
  <joint name="flange_joint" type="fixed">
    <parent link="flange_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
