//! What the URDF tests share: the Panda's text and a small robot.
#![allow(dead_code)]

use cyclik_urdf::{ChainOptions, Robot};

pub const PANDA: &str = include_str!("../../../../data/robots/panda.urdf");
pub const UR5: &str = include_str!("../../../../data/robots/ur5.urdf");

pub fn panda(opts: &ChainOptions) -> Result<Robot, cyclik_urdf::UrdfError> {
    Robot::from_str_named(PANDA, "panda.urdf", opts)
}

/// A small robot: base -j1(revolute z)- l1 -fix- l2 -j2(prismatic x)- l3 -j3(continuous y)- l4,
/// with a side link on l1 (a revolute "finger") and `extra` spliced in.
pub fn toy(extra: &str, j3_type: &str) -> String {
    format!(
        r#"<robot name="toy">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0 0.1 0" rpy="0.3 0 0"/><mass value="1"/>
    <inertia ixx="0.05" ixy="0.01" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="l3"/>
  <link name="l4"><inertial><mass value="0.5"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="side"><inertial><mass value="0.25"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 2"/><limit lower="0.5" upper="1" velocity="1" effort="1"/></joint>
  <joint name="fix" type="fixed"><parent link="l1"/><child link="l2"/><origin xyz="0.4 0 0" rpy="0 0.5 0"/></joint>
  <joint name="j2" type="prismatic"><parent link="l2"/><child link="l3"/>
    <axis xyz="1 0 0"/><limit lower="-0.2" upper="0.2" velocity="1" effort="1"/></joint>
  <joint name="j3" type="{j3_type}"><parent link="l3"/><child link="l4"/>
    <origin xyz="0 0.2 0"/><axis xyz="0 1 0"/></joint>
  <joint name="finger" type="revolute"><parent link="l1"/><child link="side"/>
    <origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  {extra}
</robot>"#
    )
}

/// `depth` nested `<x>` elements.
pub fn nested(depth: usize) -> String {
    "<x>".repeat(depth) + &"</x>".repeat(depth)
}
