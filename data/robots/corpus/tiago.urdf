<?xml version="1.0"?>
<!--
tiago: the chain torso_lift_link -> wrist_ft_tool_link of example-robot-data 6.0.0's
robots/tiago_description/robots/tiago_no_hand.urdf (pip install example-robot-data),
licence of the robot's description: Apache-2.0; example-robot-data: BSD-3-Clause.
Modified: pruned to the base link and the chain's subtree and stripped to
kinematics and inertials (no visuals, collisions, meshes, materials, gazebo,
transmissions) by scripts/corpus.py and scripts/strip_urdf.py; numbers unchanged.
See data/robots/corpus/LICENSES.md.
-->
<robot name="tiago">
  <link name="torso_lift_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.04361 -0.00116 -0.17334" />
      <mass value="6.93198" />
      <inertia ixx="0.24487000000" ixy="-0.00145600000" ixz="-0.00974200000" iyy="0.24926900000" iyz="0.00828100000" izz="0.09039500000" />
    </inertial>
  </link>
  <link name="arm_1_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.063989 0.022546 -0.014608" />
      <mass value="2.083078" />
      <inertia ixx="0.003060504572445" ixy="0.002364723186022" ixz="0.001495245689439" iyy="0.008630326004235" iyz="0.000522540423519" izz="0.009347757530069" />
    </inertial>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link" />
    <child link="arm_1_link" />
    <origin rpy="0 0 -1.57079632679" xyz="0.15505 0.014 -0.151" />
    <axis xyz="0 0 1" />
    <limit effort="39.0" lower="0.0" upper="2.74889357189" velocity="2.7" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.035264 0.000327 0.008489" />
      <mass value="1.792499" />
      <inertia ixx="0.001683" ixy="-0.000010" ixz="-0.000387" iyy="0.004708" iyz="-0.000028" izz="0.004780" />
    </inertial>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link" />
    <child link="arm_2_link" />
    <origin rpy="1.57079632679 0.0 0.0" xyz="0.125 0.0165 -0.031" />
    <axis xyz="0 0 1" />
    <limit effort="39.0" lower="-1.57079632679" upper="1.0908307825" velocity="3.66" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.007956 0.005368 -0.136320" />
      <mass value="2.275860" />
      <inertia ixx="0.018178" ixy="-0.000143" ixz="0.001379" iyy="0.018552" iyz="-0.000888" izz="0.002774" />
    </inertial>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link" />
    <child link="arm_3_link" />
    <origin rpy="-1.57079632679 0.0 1.57079632679" xyz="0.0895 0.0 0.0015" />
    <axis xyz="0 0 1" />
    <limit effort="17.86" lower="-3.53429173529" upper="1.57079632679" velocity="4.58" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="-0.095658 0.014666 0.018133" />
      <mass value="1.892788" />
      <inertia ixx="0.002542" ixy="-0.000956" ixz="-0.001457" iyy="0.011789" iyz="0.000229" izz="0.012058" />
    </inertial>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link" />
    <child link="arm_4_link" />
    <origin rpy="-1.57079632679 -1.57079632679 0.0" xyz="-0.02 -0.027 -0.222" />
    <axis xyz="0 0 1" />
    <limit effort="17.86" lower="-0.392699081699" upper="2.35619449019" velocity="4.58" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00003 -0.00028 0.07831" />
      <mass value="1.07424" />
      <inertia ixx="0.00168000000" ixy="0.00000100000" ixz="-0.00001500000" iyy="0.00160300000" iyz="-0.00001900000" izz="0.00040400000" />
    </inertial>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link" />
    <child link="arm_5_link" />
    <origin rpy="0.0 -1.57079632679 0.0" xyz="-0.162 0.02 0.027" />
    <axis xyz="0 0 1" />
    <limit effort="3" lower="-2.09439510239" upper="2.09439510239" velocity="1.95" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00531 0.00021 0.00002" />
      <mass value="0.28722" />
      <inertia ixx="0.00005900000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00010600000" iyz="0.00000000000" izz="0.00012600000" />
    </inertial>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link" />
    <child link="arm_6_link" />
    <origin rpy="0.0 -1.57079632679 -1.57079632679" xyz="0 0 0.15" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-1.41371669412" upper="1.41371669412" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_7_link">
    <inertial>
      <origin rpy="0.00000 0.00000 0.00000" xyz="0.00011 -0.00034 0.02405" />
      <mass value="0.05935" />
      <inertia ixx="0.00001400000" ixy="-0.00000000000" ixz="-0.00000000000" iyy="0.00001400000" iyz="0.00000000000" izz="0.00000400000" />
    </inertial>
  </link>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link" />
    <child link="arm_7_link" />
    <origin rpy="1.57079632679 0.0 1.57079632679" xyz="0 0 0" />
    <axis xyz="0 0 1" />
    <limit effort="6.6" lower="-2.09439510239" upper="2.09439510239" velocity="1.76" />
    <dynamics damping="1.0" friction="1.0" />
  </joint>
  <link name="arm_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link" />
    <child link="arm_tool_link" />
    <origin rpy="1.57079632679 -1.57079632679 3.14159265359" xyz="0 0 0.046" />
  </joint>
  <link name="wrist_ft_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link" />
    <child link="wrist_ft_link" />
    <origin rpy="1.57079632679 0 1.57079632679" xyz="0.00785 0 0" />
  </joint>
  <link name="wrist_ft_tool_link">
    <inertial>
      <mass value="0.1" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link" />
    <child link="wrist_ft_tool_link" />
    <origin rpy="-1.57079632679 -1.57079632679 0" xyz="0 0 0.012725" />
  </joint>
</robot>
