<!--
  Workcell scene template (MuJoCo 2.2.2 MJCF), WITHOUT arms and parts.
  buildScene() replaces the marker comments <!- - ARMS - ->, <!- - PARTS - ->,
  <!- - ACTUATORS - -> and <!- - SENSORS - -> with generated content; the template
  also compiles on its own.

  Frame: z up, table top at z = 0.75, table 1.6 (x) by 0.8 (y) centred at the origin.
  Arms are mounted on the -y table edge, the human works on the +y side.

  Contact bits (contype / conaffinity), shared with the URDF converter:
    bit 0 (1): static scene (floor, table, bins, tray)   contype 1, conaffinity 0
    bit 1 (2): parts                                      contype 2, conaffinity 15
    bit 2 (4): arm links and gripper body                 contype 4, conaffinity 29
    bit 3 (8): finger pads                                contype 8, conaffinity 21
    bit 4 (16): people                                    contype 16, conaffinity 2
  Parts touch everything; arm links and pads touch the static scene, every arm (their own
  too, but for the link pairs an arm's import excludes) and people; pads never touch pads
  (a gripper's own pads meet only when it closes on nothing). People are mocap bodies:
  MuJoCo never collides them with the static scene or with each other.
-->
<mujoco model="workcell">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <!-- these sizes serve the template compiled alone: buildScene() replaces them with sizes computed
       from the scene it built (sim::sceneBufferSizes). Each mjData of MuJoCo 2.2 holds njmax x njmax
       matrices (njmax 3000 made each mjData 360 MB), so njmax stays tight and the stack explicit -->
  <size njmax="400" nconmax="100" nstack="600000"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.35 0.37 0.4"
             rgb2="0.3 0.32 0.35" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
    <material name="table_mat" rgba="0.75 0.7 0.62 1"/>
    <material name="leg_mat" rgba="0.3 0.3 0.32 1"/>
    <material name="bin_mat" rgba="0.15 0.35 0.7 1"/>
    <material name="tray_mat" rgba="0.2 0.55 0.3 1"/>
    <material name="slot_mat" rgba="0.9 0.9 0.9 1"/>
    <material name="human_mat" rgba="0.9 0.8 0.1 0.6"/>
  </asset>

  <default>
    <default class="static">
      <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
    </default>
    <default class="marker">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="0 -1.5 3" dir="0 0.5 -1" directional="true" diffuse="0.7 0.7 0.7" castshadow="true"/>
    <light name="fill" pos="0 1.5 3" dir="0 -0.5 -1" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>

    <geom name="floor" class="static" type="plane" size="4 4 0.1" material="floor_mat"/>

    <!-- shared assembly table: top surface at z = 0.75 -->
    <body name="table" pos="0 0 0">
      <geom name="table_top" class="static" type="box" size="0.8 0.4 0.02" pos="0 0 0.73" material="table_mat"/>
      <geom name="table_leg1" class="static" type="box" size="0.03 0.03 0.355" pos="0.75 0.35 0.355" material="leg_mat"/>
      <geom name="table_leg2" class="static" type="box" size="0.03 0.03 0.355" pos="-0.75 0.35 0.355" material="leg_mat"/>
      <geom name="table_leg3" class="static" type="box" size="0.03 0.03 0.355" pos="0.75 -0.35 0.355" material="leg_mat"/>
      <geom name="table_leg4" class="static" type="box" size="0.03 0.03 0.355" pos="-0.75 -0.35 0.355" material="leg_mat"/>
      <site name="table_centre" pos="0 0 0.75" size="0.01" rgba="1 1 1 0.3"/>
      <!-- nominal arm mount points on the -y edge -->
      <site name="station_left" pos="-0.45 -0.3 0.75" size="0.01" rgba="1 0 0 0.3"/>
      <site name="station_right" pos="0.45 -0.3 0.75" size="0.01" rgba="0 0 1 0.3"/>
    </body>

    <!-- part bins: shallow open boxes on the table, inner 0.2 x 0.2, floor top at z = 0.76 -->
    <body name="bin_left" pos="-0.6 0.15 0.75">
      <geom name="bin_left_floor" class="static" type="box" size="0.11 0.11 0.005" pos="0 0 0.005" material="bin_mat"/>
      <geom name="bin_left_wall_px" class="static" type="box" size="0.005 0.11 0.02" pos="0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_left_wall_nx" class="static" type="box" size="0.005 0.11 0.02" pos="-0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_left_wall_py" class="static" type="box" size="0.11 0.005 0.02" pos="0 0.105 0.03" material="bin_mat"/>
      <geom name="bin_left_wall_ny" class="static" type="box" size="0.11 0.005 0.02" pos="0 -0.105 0.03" material="bin_mat"/>
      <site name="bin_left" pos="0 0 0.01" size="0.01" rgba="1 1 1 0.3"/>
    </body>
    <body name="bin_right" pos="0.6 0.15 0.75">
      <geom name="bin_right_floor" class="static" type="box" size="0.11 0.11 0.005" pos="0 0 0.005" material="bin_mat"/>
      <geom name="bin_right_wall_px" class="static" type="box" size="0.005 0.11 0.02" pos="0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_right_wall_nx" class="static" type="box" size="0.005 0.11 0.02" pos="-0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_right_wall_py" class="static" type="box" size="0.11 0.005 0.02" pos="0 0.105 0.03" material="bin_mat"/>
      <geom name="bin_right_wall_ny" class="static" type="box" size="0.11 0.005 0.02" pos="0 -0.105 0.03" material="bin_mat"/>
      <site name="bin_right" pos="0 0 0.01" size="0.01" rgba="1 1 1 0.3"/>
    </body>

    <!-- kit tray: flat plate (top at z = 0.76) with one marked slot per part -->
    <body name="kit_tray" pos="0 0 0.75">
      <geom name="kit_tray_plate" class="static" type="box" size="0.2 0.06 0.005" pos="0 0 0.005" material="tray_mat"/>
      <geom name="slot_1_mark" class="marker" type="box" size="0.03 0.03 0.0005" pos="-0.135 0 0.0105" material="slot_mat"/>
      <geom name="slot_2_mark" class="marker" type="box" size="0.03 0.03 0.0005" pos="-0.045 0 0.0105" material="slot_mat"/>
      <geom name="slot_3_mark" class="marker" type="box" size="0.03 0.03 0.0005" pos="0.045 0 0.0105" material="slot_mat"/>
      <geom name="slot_4_mark" class="marker" type="box" size="0.03 0.03 0.0005" pos="0.135 0 0.0105" material="slot_mat"/>
      <site name="slot_1" pos="-0.135 0 0.01" size="0.005" rgba="1 0 0 0.5"/>
      <site name="slot_2" pos="-0.045 0 0.01" size="0.005" rgba="1 0 0 0.5"/>
      <site name="slot_3" pos="0.045 0 0.01" size="0.005" rgba="1 0 0 0.5"/>
      <site name="slot_4" pos="0.135 0 0.01" size="0.005" rgba="1 0 0 0.5"/>
    </body>

    <!-- shared zones: box sites named zone_NAME. A worker takes a zone before a motion that ends in it
         and frees it once its tool is out and no motion of its heads back in; another worker's motion
         into it waits (wait_zone). Each box leaves room for a gripper beside what it covers. -->
    <site name="zone_tray" type="box" pos="0 0 0.9" size="0.26 0.1 0.15" group="5" rgba="0.2 0.55 0.3 0.15"/>
    <site name="zone_bin_left" type="box" pos="-0.6 0.15 0.9" size="0.13 0.13 0.15" group="5" rgba="0.15 0.35 0.7 0.15"/>
    <site name="zone_bin_right" type="box" pos="0.6 0.15 0.9" size="0.13 0.13 0.15" group="5" rgba="0.15 0.35 0.7 0.15"/>

    <!-- human station: floor marker 1 m from the +y table edge -->
    <geom name="station_human_mark" class="marker" type="cylinder" size="0.3 0.001" pos="0 1.4 0.001" material="human_mat"/>
    <site name="station_human" pos="0 1.4 0.002" size="0.02" rgba="1 1 0 1"/>

    <camera name="overview" pos="0 -2.4 2.3" mode="targetbody" target="table" fovy="45"/>
    <camera name="cam_left" pos="-1.3 -1.0 1.6" mode="targetbody" target="kit_tray" fovy="45"/>
    <camera name="cam_right" pos="1.3 -1.0 1.6" mode="targetbody" target="kit_tray" fovy="45"/>
    <camera name="cam_human" pos="0 1.45 1.65" mode="targetbody" target="kit_tray" fovy="60"/>

    <!-- ARMS -->

    <!-- PARTS -->
  </worldbody>

  <actuator>
    <!-- ACTUATORS -->
  </actuator>

  <sensor>
    <!-- SENSORS -->
  </sensor>
</mujoco>
