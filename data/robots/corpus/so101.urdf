<?xml version="1.0"?>
<!--
so101: the chain base_link -> gripper_frame_link of example-robot-data 6.0.0's
robots/so_arm_description/urdf/so101.urdf (pip install example-robot-data),
licence of the robot's description: Apache-2.0; example-robot-data: BSD-3-Clause.
Modified: pruned to the base link and the chain's subtree and stripped to
kinematics and inertials (no visuals, collisions, meshes, materials, gazebo,
transmissions) by scripts/corpus.py and scripts/strip_urdf.py; numbers unchanged.
See data/robots/corpus/LICENSES.md.
-->
<robot name="so101_new_calib">
  <link name="base_link">
    <inertial>
      <origin xyz="0.0137179 -5.19711e-05 0.0334843" rpy="0 0 0" />
      <mass value="0.147" />
      <inertia ixx="0.000114686" ixy="-4.59787e-07" ixz="4.97151e-06" iyy="0.000136117" iyz="9.75275e-08" izz="0.000130364" />
    </inertial>
  </link>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="-0.0307604 -1.66727e-05 -0.0252713" rpy="0 0 0" />
      <mass value="0.100006" />
      <inertia ixx="8.3759e-05" ixy="7.55525e-08" ixz="-1.16342e-06" iyy="8.10403e-05" iyz="1.54663e-07" izz="2.39783e-05" />
    </inertial>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.0898471 -0.00838224 0.0184089" rpy="0 0 0" />
      <mass value="0.103" />
      <inertia ixx="4.08002e-05" ixy="-1.97819e-05" ixz="-4.03016e-08" iyy="0.000147318" iyz="8.97326e-09" izz="0.000142487" />
    </inertial>
  </link>
  <link name="lower_arm_link">
    <inertial>
      <origin xyz="-0.0980701 0.00324376 0.0182831" rpy="0 0 0" />
      <mass value="0.104" />
      <inertia ixx="2.87438e-05" ixy="7.41152e-06" ixz="1.26409e-06" iyy="0.000159844" iyz="-4.90188e-08" izz="0.00014529" />
    </inertial>
  </link>
  <link name="wrist_link">
    <inertial>
      <origin xyz="-0.000103312 -0.0386143 0.0281156" rpy="0 0 0" />
      <mass value="0.079" />
      <inertia ixx="3.68263e-05" ixy="1.7893e-08" ixz="-5.28128e-08" iyy="2.5391e-05" iyz="3.6412e-06" izz="2.1e-05" />
    </inertial>
  </link>
  <link name="gripper_link">
    <inertial>
      <origin xyz="0.000213627 0.000245138 -0.025187" rpy="0 0 0" />
      <mass value="0.087" />
      <inertia ixx="2.75087e-05" ixy="-3.35241e-07" ixz="-5.7352e-06" iyy="4.33657e-05" iyz="-5.17847e-08" izz="3.45059e-05" />
    </inertial>
  </link>
  <link name="gripper_frame_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="gripper_frame_joint" type="fixed">
    <origin xyz="-0.0079 -0.000218121 -0.0981274" rpy="0 3.14159 0" />
    <parent link="gripper_link" />
    <child link="gripper_frame_link" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="moving_jaw_so101_v1_link">
    <inertial>
      <origin xyz="-0.00157495 -0.0300244 0.0192755" rpy="0 0 0" />
      <mass value="0.012" />
      <inertia ixx="6.61427e-06" ixy="-3.19807e-07" ixz="-5.90717e-09" iyy="1.89032e-06" iyz="-1.09945e-07" izz="5.28738e-06" />
    </inertial>
  </link>
  <joint name="gripper" type="revolute">
    <origin xyz="0.0202 0.0188 -0.0234" rpy="1.5708 -5.24284e-08 -1.41553e-15" />
    <parent link="gripper_link" />
    <child link="moving_jaw_so101_v1_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-0.174533" upper="1.74533" />
  </joint>
  <joint name="wrist_roll" type="revolute">
    <origin xyz="5.55112e-17 -0.0611 0.0181" rpy="1.5708 0.0486795 3.14159" />
    <parent link="wrist_link" />
    <child link="gripper_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-2.74385" upper="2.84121" />
  </joint>
  <joint name="wrist_flex" type="revolute">
    <origin xyz="-0.1349 0.0052 3.62355e-17" rpy="4.02456e-15 8.67362e-16 -1.5708" />
    <parent link="lower_arm_link" />
    <child link="wrist_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-1.65806" upper="1.65806" />
  </joint>
  <joint name="elbow_flex" type="revolute">
    <origin xyz="-0.11257 -0.028 1.73763e-16" rpy="-3.63608e-16 8.74301e-16 1.5708" />
    <parent link="upper_arm_link" />
    <child link="lower_arm_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-1.69" upper="1.69" />
  </joint>
  <joint name="shoulder_lift" type="revolute">
    <origin xyz="-0.0303992 -0.0182778 -0.0542" rpy="-1.5708 -1.5708 0" />
    <parent link="shoulder_link" />
    <child link="upper_arm_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-1.74533" upper="1.74533" />
  </joint>
  <joint name="shoulder_pan" type="revolute">
    <origin xyz="0.0388353 -8.97657e-09 0.0624" rpy="3.14159 4.18253e-17 -3.14159" />
    <parent link="base_link" />
    <child link="shoulder_link" />
    <axis xyz="0 0 1" />
    <limit effort="10" velocity="10" lower="-1.91986" upper="1.91986" />
  </joint>
</robot>
