<?xml version="1.0"?>
<!--
xarm7: the chain world -> link_eef of example-robot-data 6.0.0's
robots/xarm_description/urdf/xarm7.urdf (pip install example-robot-data),
licence of the robot's description: BSD-3-Clause; example-robot-data: BSD-3-Clause.
Modified: pruned to the base link and the chain's subtree and stripped to
kinematics and inertials (no visuals, collisions, meshes, materials, gazebo,
transmissions) by scripts/corpus.py and scripts/strip_urdf.py; numbers unchanged.
See data/robots/corpus/LICENSES.md.
-->
<robot name="UF_ROBOT">
  <link name="world" />
  <joint name="world_joint" type="fixed">
    <parent link="world" />
    <child link="link_base" />
    <origin rpy="0 0 0" xyz="0 0 0" />
  </joint>
  <link name="link_base">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.021131 -0.0016302 0.056488" />
      <mass value="0.88556" />
      <inertia ixx="0.0030595" ixy="0.00012259" ixz="-0.00062705" iyy="0.0037783" iyz="0.00027023" izz="0.0020125" />
    </inertial>
  </link>
  <link name="link1">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.0002 0.02905 -0.01233" />
      <mass value="2.382" />
      <inertia ixx="0.0056905" ixy="-1.579e-05" ixz="5.125e-06" iyy="0.0049566" iyz="-0.000873378" izz="0.003316654" />
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.267" />
    <parent link="link_base" />
    <child link="link1" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="10" friction="1" />
  </joint>
  <link name="link2">
    <inertial>
      <origin rpy="0 0 0" xyz="0.00022 -0.12856 0.01735" />
      <mass value="1.869" />
      <inertia ixx="0.0095989" ixy="1.541e-06" ixz="5.56e-06" iyy="0.00382472" iyz="-0.00317156" izz="0.007565669" />
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <origin rpy="-1.5708 0 0" xyz="0 0 0" />
    <parent link="link1" />
    <child link="link2" />
    <axis xyz="0 0 1" />
    <limit effort="50" lower="-2.059" upper="2.0944" velocity="3.14" />
    <dynamics damping="10" friction="1" />
  </joint>
  <link name="link3">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0466 -0.02463 -0.00768" />
      <mass value="1.6383" />
      <inertia ixx="0.00310955" ixy="0.00030837" ixz="-0.00058453" iyy="0.00264483" iyz="0.000338893" izz="0.0026624" />
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0 -0.293 0" />
    <parent link="link2" />
    <child link="link3" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link4">
    <inertial>
      <origin rpy="0 0 0" xyz="0.07047 -0.11575 0.012" />
      <mass value="1.7269" />
      <inertia ixx="0.005889" ixy="0.00137112" ixz="0.00088143" iyy="0.00359703" iyz="-0.001762155" izz="0.00543244" />
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.0525 0 0" />
    <parent link="link3" />
    <child link="link4" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-0.19198" upper="3.927" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link5">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.00032 0.01604 -0.026" />
      <mass value="1.3203" />
      <inertia ixx="0.00534665" ixy="1.5117e-05" ixz="-3.69e-07" iyy="0.0049779" iyz="-0.00022132" izz="0.0013624" />
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0.0775 -0.3425 0" />
    <parent link="link4" />
    <child link="link5" />
    <axis xyz="0 0 1" />
    <limit effort="30" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="5" friction="1" />
  </joint>
  <link name="link6">
    <inertial>
      <origin rpy="0 0 0" xyz="0.06469 0.03278 0.02141" />
      <mass value="1.325" />
      <inertia ixx="0.0014745" ixy="-0.000488" ixz="0.0002953" iyy="0.0019037" iyz="0.00014749" izz="0.0023652" />
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <origin rpy="1.5708 0 0" xyz="0 0 0" />
    <parent link="link5" />
    <child link="link6" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-1.69297" upper="3.141592653589793" velocity="3.14" />
    <dynamics damping="2" friction="1" />
  </joint>
  <link name="link7">
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.00677 -0.01098" />
      <mass value="0.17" />
      <inertia ixx="9.3e-05" ixy="-0.0" ixz="-0.0" iyy="5.87e-05" iyz="-3.6e-06" izz="0.000132" />
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <origin rpy="-1.5708 0 0" xyz="0.076 0.097 0" />
    <parent link="link6" />
    <child link="link7" />
    <axis xyz="0 0 1" />
    <limit effort="20" lower="-6.283185307179586" upper="6.283185307179586" velocity="3.14" />
    <dynamics damping="2" friction="1" />
  </joint>
  <link name="link_eef" />
  <joint name="joint_eef" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0" />
    <parent link="link7" />
    <child link="link_eef" />
  </joint>
</robot>
