<?xml version="1.0"?>
<!--
human: the chain middle_thorax -> left_hand of example-robot-data 6.0.0's
robots/human_description/robots/human.urdf (pip install example-robot-data),
licence of the robot's description: BSD-2-Clause; example-robot-data: BSD-3-Clause.
Modified: pruned to the base link and the chain's subtree and stripped to
kinematics and inertials (no visuals, collisions, meshes, materials, gazebo,
transmissions) by scripts/corpus.py and scripts/strip_urdf.py; numbers unchanged.
See data/robots/corpus/LICENSES.md.
-->
<robot name="human_36dof_ISB_model">
  <link name="middle_thorax">
    <inertial>
      <mass value="11.97" />
      <origin xyz="-0.009 0.127 -0.001" rpy="0 -0 0" />
      <inertia ixx="0.05463" ixy="0.02428" ixz="-0.0003" iyy="0.04683" iyz="-0.0012" izz="0.05875" />
    </inertial>
  </link>
  <joint name="left_clavicle_joint_X" type="revolute">
    <origin xyz="0 0.176 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="middle_thorax" />
    <child link="left_clavicle" />
    <limit effort="100" velocity="14.0" lower="-0.349066" upper="1.0472" />
  </joint>
  <link name="left_clavicle">
    <inertial>
      <mass value="0.15600" />
      <origin xyz="-0.011096 0.00637 0.05417" rpy="0 -0 0" />
      <inertia ixx="0.000244475910987392" ixy="-3.13116477521894e-06" ixz="-6.28348311160782e-05" iyy="0.000259091764354603" iyz="4.16006826280581e-05" izz="5.52984590300221e-05" />
    </inertial>
  </link>
  <joint name="left_shoulder_Z" type="revolute">
    <origin xyz="0.008 -0.075 -0.21" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_clavicle" />
    <child link="left_upperarm_virtual" />
    <limit effort="92" velocity="17.6" lower="-3.14159" upper="3.14159" />
  </joint>
  <link name="left_upperarm_virtual" />
  <joint name="left_shoulder_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="left_upperarm_virtual" />
    <child link="left_upperarm_virtual_2" />
    <limit effort="71" velocity="6.0" lower="-1.0472" upper="3.14159" />
  </joint>
  <link name="left_upperarm_virtual_2" />
  <joint name="left_shoulder_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 -1 0" />
    <parent link="left_upperarm_virtual_2" />
    <child link="left_upperarm" />
    <limit effort="52" velocity="6.0" lower="-1.5708" upper="3.14159" />
  </joint>
  <link name="left_upperarm">
    <inertial>
      <mass value="1.8" />
      <origin xyz="0.005 -0.125 -0.007" rpy="0 -0 0" />
      <inertia ixx="0.01314" ixy="0.00049" ixz="0.00034" iyy="0.00268" iyz="0.00005" izz="0.014" />
    </inertial>
  </link>
  <joint name="left_elbow_Z" type="revolute">
    <origin xyz="0 -0.276 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_upperarm" />
    <child link="left_lowerarm_virtual" />
    <limit effort="77" velocity="19.9" lower="0" upper="2.617991667" />
  </joint>
  <link name="left_lowerarm_virtual" />
  <joint name="left_elbow_Y" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="0 -1 0" />
    <parent link="left_lowerarm_virtual" />
    <child link="left_lowerarm" />
    <limit effort="15" velocity="6.0" lower="-0.349066" upper="3.14159" />
  </joint>
  <link name="left_lowerarm">
    <inertial>
      <mass value="1.28" />
      <origin xyz="0.003 -0.12 0.004" rpy="0 -0 0" />
      <inertia ixx="0.00825" ixy="0.00009" ixz="0.00004" iyy="0.00127" iyz="-0.00067" izz="0.00767" />
    </inertial>
  </link>
  <joint name="left_wrist_Z" type="revolute">
    <origin xyz="0 -0.287 0" rpy="0 -0 0" />
    <axis xyz="0 0 1" />
    <parent link="left_lowerarm" />
    <child link="left_hand_virtual" />
    <limit effort="185" velocity="25.0" lower="-1.5708" upper="1.5708" />
  </joint>
  <link name="left_hand_virtual" />
  <joint name="left_wrist_X" type="revolute">
    <origin xyz="0 0 0" rpy="0 -0 0" />
    <axis xyz="1 0 0" />
    <parent link="left_hand_virtual" />
    <child link="left_hand" />
    <limit effort="100" velocity="6.0" lower="-0.785398" upper="0.785398" />
  </joint>
  <link name="left_hand">
    <inertial>
      <mass value="0.45" />
      <origin xyz="0.015 -0.153 0.014" rpy="0 -0 0" />
      <inertia ixx="0.00558" ixy="0.00073" ixz="0.00034" iyy="0.00216" iyz="-0.0006" izz="0.0047" />
    </inertial>
  </link>
</robot>
