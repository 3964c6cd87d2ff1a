<?xml version="1.0" ?>
<!-- A small X-configuration quadrotor written by quadsim in the gym-pybullet-drones dialect:
     rotor data in <properties>, rotors at the <inertial><origin> of massless prop links on
     fixed joints with no origin. Numbers are quadsim's own (not a real vehicle). -->
<robot name="gym_x">
  <properties arm="0.1" kf="2.0e-9" km="4.0e-11" thrust2weight="2.0" max_speed_kmh="40" gnd_eff_coeff="11.0" prop_radius="0.05" drag_coeff_xy="1.0e-6" drag_coeff_z="2.0e-6" dw_coeff_1="2000.0" dw_coeff_2=".16" dw_coeff_3="-.11" />
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="2.0e-3" ixy="0.0" ixz="0.0" iyy="2.5e-3" iyz="0.0" izz="4.0e-3"/>
    </inertial>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="prop0_link">
    <inertial><origin rpy="0 0 0" xyz="0.07 -0.07 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="prop0_joint" type="fixed"><parent link="base_link"/><child link="prop0_link"/></joint>
  <link name="prop1_link">
    <inertial><origin rpy="0 0 0" xyz="-0.07 -0.07 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="prop1_joint" type="fixed"><parent link="base_link"/><child link="prop1_link"/></joint>
  <link name="prop2_link">
    <inertial><origin rpy="0 0 0" xyz="-0.07 0.07 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="prop2_joint" type="fixed"><parent link="base_link"/><child link="prop2_link"/></joint>
  <link name="prop3_link">
    <inertial><origin rpy="0 0 0" xyz="0.07 0.07 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="prop3_joint" type="fixed"><parent link="base_link"/><child link="prop3_link"/></joint>
  <link name="center_of_mass_link">
    <inertial><origin rpy="0 0 0" xyz="0 0 0"/><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>
  <joint name="center_of_mass_joint" type="fixed"><parent link="base_link"/><child link="center_of_mass_link"/></joint>
</robot>
