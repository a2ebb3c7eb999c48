<!--
  Mixed-arms cell (MuJoCo 2.2.2 MJCF), WITHOUT arms and parts: the scene of jobs/mixed-arms.
  buildScene() replaces the marker comments <!- - ARMS - ->, <!- - PARTS - ->,
  <!- - ACTUATORS - -> and <!- - SENSORS - -> with generated content; the file
  also compiles on its own.

  Frame: z up. Two tables, both with their top at z = 0.75:
    assembly table 1.2 (x) by 0.8 (y) centred at the origin. The two arms face each other across it:
      the 6-DoF arm on the -y edge at (-0.3, -0.32), the 7-DoF arm on the +y edge at (0.3, 0.32).
      Between them the kit tray (slots along x at y = 0), a bin at each end (each in reach of one
      arm) and two feed pads (each in reach of both arms).
    supply table 0.6 (x) by 1.0 (y) centred at (1.85, 0): 0.95 m clear of the assembly table, so a
      person walks between the tables; it holds the spares tote and the drop spot for spares.
  The person's station is on the floor in the aisle, at (1.1, 0.9).

  Contact bits (contype / conaffinity), shared with the URDF converter:
    bit 0 (1): static scene (floor, tables, bins, tray)   contype 1, conaffinity 0
    bit 1 (2): parts                                       contype 2, conaffinity 15
    bit 2 (4): arm links and gripper body                  contype 4, conaffinity 0
    bit 3 (8): finger pads                                 contype 8, conaffinity 0
  Only parts accept contacts, so parts touch everything, while arm-arm, arm-table
  and pad-pad pairs never collide.
-->
<mujoco model="mixed_arms">
  <compiler angle="radian" inertiafromgeom="auto"/>
  <option timestep="0.002" integrator="implicit" cone="elliptic" impratio="10"/>
  <!-- sizes for the file compiled alone: buildScene() replaces them with sizes computed from the
       scene it built (sim::sceneBufferSizes) -->
  <size njmax="400" nconmax="100" nstack="600000"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.36 0.36 0.34"
             rgb2="0.31 0.31 0.3" width="512" height="512"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0.05"/>
    <material name="table_mat" rgba="0.72 0.72 0.7 1"/>
    <material name="supply_mat" rgba="0.62 0.55 0.45 1"/>
    <material name="leg_mat" rgba="0.3 0.3 0.32 1"/>
    <material name="bin_mat" rgba="0.8 0.45 0.1 1"/>
    <material name="tote_mat" rgba="0.25 0.3 0.35 1"/>
    <material name="tray_mat" rgba="0.2 0.45 0.6 1"/>
    <material name="slot_mat" rgba="0.9 0.9 0.9 1"/>
    <material name="feed_mat" rgba="0.95 0.85 0.2 1"/>
    <material name="aisle_mat" rgba="0.9 0.8 0.1 0.12"/>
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
    <light name="key" pos="0.6 -1.5 3" dir="0 0.5 -1" directional="true" diffuse="0.7 0.7 0.7" castshadow="true"/>
    <light name="fill" pos="0.6 1.5 3" dir="0 -0.5 -1" directional="true" diffuse="0.3 0.3 0.3" castshadow="false"/>

    <geom name="floor" class="static" type="plane" size="4 4 0.1" material="floor_mat"/>

    <!-- assembly table: top surface at z = 0.75, x -0.6..0.6, y -0.4..0.4 -->
    <body name="table" pos="0 0 0">
      <geom name="table_top" class="static" type="box" size="0.6 0.4 0.02" pos="0 0 0.73" material="table_mat"/>
      <geom name="table_leg1" class="static" type="box" size="0.03 0.03 0.355" pos="0.55 0.35 0.355" material="leg_mat"/>
      <geom name="table_leg2" class="static" type="box" size="0.03 0.03 0.355" pos="-0.55 0.35 0.355" material="leg_mat"/>
      <geom name="table_leg3" class="static" type="box" size="0.03 0.03 0.355" pos="0.55 -0.35 0.355" material="leg_mat"/>
      <geom name="table_leg4" class="static" type="box" size="0.03 0.03 0.355" pos="-0.55 -0.35 0.355" material="leg_mat"/>
      <site name="table_centre" pos="0 0 0.75" size="0.01" rgba="1 1 1 0.3"/>
      <!-- nominal arm mount points, one on each long edge, facing each other -->
      <site name="station_front" pos="-0.3 -0.32 0.75" size="0.01" rgba="1 0 0 0.3"/>
      <site name="station_back" pos="0.3 0.32 0.75" size="0.01" rgba="0 0 1 0.3"/>
    </body>

    <!-- supply table: top surface at z = 0.75, x 1.55..2.15, y -0.5..0.5 -->
    <body name="supply_table" pos="1.85 0 0">
      <geom name="supply_top" class="static" type="box" size="0.3 0.5 0.02" pos="0 0 0.73" material="supply_mat"/>
      <geom name="supply_leg1" class="static" type="box" size="0.03 0.03 0.355" pos="0.25 0.45 0.355" material="leg_mat"/>
      <geom name="supply_leg2" class="static" type="box" size="0.03 0.03 0.355" pos="-0.25 0.45 0.355" material="leg_mat"/>
      <geom name="supply_leg3" class="static" type="box" size="0.03 0.03 0.355" pos="0.25 -0.45 0.355" material="leg_mat"/>
      <geom name="supply_leg4" class="static" type="box" size="0.03 0.03 0.355" pos="-0.25 -0.45 0.355" material="leg_mat"/>
      <site name="supply_centre" pos="0 0 0.75" size="0.01" rgba="1 1 1 0.3"/>
      <!-- where the person sets spares down: on the near half, 0.15 in from the aisle edge -->
      <geom name="supply_drop_mark" class="marker" type="box" size="0.05 0.05 0.0005" pos="-0.15 -0.15 0.7505" material="feed_mat"/>
      <site name="supply_drop" pos="-0.15 -0.15 0.75" size="0.01" rgba="1 0 0 0.5"/>
    </body>

    <!-- spares tote on the far half of the supply table: an open box, inner 0.3 x 0.2, 0.08 deep -->
    <body name="spares_tote" pos="1.95 0.2 0.75">
      <geom name="spares_tote_floor" class="static" type="box" size="0.16 0.11 0.005" pos="0 0 0.005" material="tote_mat"/>
      <geom name="spares_tote_wall_px" class="static" type="box" size="0.005 0.11 0.04" pos="0.155 0 0.05" material="tote_mat"/>
      <geom name="spares_tote_wall_nx" class="static" type="box" size="0.005 0.11 0.04" pos="-0.155 0 0.05" material="tote_mat"/>
      <geom name="spares_tote_wall_py" class="static" type="box" size="0.16 0.005 0.04" pos="0 0.105 0.05" material="tote_mat"/>
      <geom name="spares_tote_wall_ny" class="static" type="box" size="0.16 0.005 0.04" pos="0 -0.105 0.05" material="tote_mat"/>
    </body>

    <!-- part bins at the table ends: shallow open boxes, inner 0.2 x 0.2, floor top at z = 0.76;
         bin_west is in reach of the front arm only, bin_east of the back arm only -->
    <body name="bin_west" pos="-0.45 0.1 0.75">
      <geom name="bin_west_floor" class="static" type="box" size="0.11 0.11 0.005" pos="0 0 0.005" material="bin_mat"/>
      <geom name="bin_west_wall_px" class="static" type="box" size="0.005 0.11 0.02" pos="0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_west_wall_nx" class="static" type="box" size="0.005 0.11 0.02" pos="-0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_west_wall_py" class="static" type="box" size="0.11 0.005 0.02" pos="0 0.105 0.03" material="bin_mat"/>
      <geom name="bin_west_wall_ny" class="static" type="box" size="0.11 0.005 0.02" pos="0 -0.105 0.03" material="bin_mat"/>
      <site name="bin_west" pos="0 0 0.01" size="0.01" rgba="1 1 1 0.3"/>
    </body>
    <body name="bin_east" pos="0.45 -0.1 0.75">
      <geom name="bin_east_floor" class="static" type="box" size="0.11 0.11 0.005" pos="0 0 0.005" material="bin_mat"/>
      <geom name="bin_east_wall_px" class="static" type="box" size="0.005 0.11 0.02" pos="0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_east_wall_nx" class="static" type="box" size="0.005 0.11 0.02" pos="-0.105 0 0.03" material="bin_mat"/>
      <geom name="bin_east_wall_py" class="static" type="box" size="0.11 0.005 0.02" pos="0 0.105 0.03" material="bin_mat"/>
      <geom name="bin_east_wall_ny" class="static" type="box" size="0.11 0.005 0.02" pos="0 -0.105 0.03" material="bin_mat"/>
      <site name="bin_east" pos="0 0 0.01" size="0.01" rgba="1 1 1 0.3"/>
    </body>

    <!-- feed pads: marked spots on the table top (z = 0.75), each 0.51-0.53 m from both arm bases -->
    <geom name="feed_a_mark" class="marker" type="box" size="0.05 0.05 0.0005" pos="-0.2 0.2 0.7505" material="feed_mat"/>
    <site name="feed_a" pos="-0.2 0.2 0.75" size="0.01" rgba="1 1 1 0.3"/>
    <geom name="feed_b_mark" class="marker" type="box" size="0.05 0.05 0.0005" pos="0.2 -0.2 0.7505" material="feed_mat"/>
    <site name="feed_b" pos="0.2 -0.2 0.75" size="0.01" rgba="1 1 1 0.3"/>

    <!-- kit tray: flat plate (top at z = 0.76) with one marked slot per part, in reach of both arms -->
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

    <!-- the kit tray is shared: one arm at a time (a box site named zone_NAME is a shared zone) -->
    <site name="zone_tray" type="box" pos="0 0 0.9" size="0.26 0.1 0.15" group="5" rgba="0.2 0.55 0.3 0.15"/>

    <!-- the aisle between the tables, and the person's station in it -->
    <geom name="aisle_mark" class="marker" type="box" size="0.45 1.0 0.0005" pos="1.075 0 0.0005" material="aisle_mat"/>
    <geom name="station_human_mark" class="marker" type="cylinder" size="0.3 0.001" pos="1.1 0.9 0.001" material="human_mat"/>
    <site name="station_human" pos="1.1 0.9 0.002" size="0.02" rgba="1 1 0 1"/>

    <!-- what the overview camera looks at: the middle of the cell, between the tables (the camera is
         high, so a person in the aisle does not hide the arms) -->
    <body name="cell_centre" pos="0.8 0 0.75"/>

    <camera name="overview" pos="0.8 -2.2 3.8" mode="targetbody" target="cell_centre" fovy="50"/>
    <camera name="cam_front" pos="-1.2 -1.1 1.6" mode="targetbody" target="kit_tray" fovy="45"/>
    <camera name="cam_back" pos="-0.9 1.3 1.6" mode="targetbody" target="kit_tray" fovy="45"/>
    <camera name="cam_human" pos="1.1 0.95 1.65" mode="targetbody" target="kit_tray" fovy="60"/>
    <camera name="cam_supply" pos="0.9 -1.2 1.7" mode="targetbody" target="supply_table" fovy="50"/>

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
