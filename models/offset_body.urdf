<?xml version="1.0"?>
<!-- Test airframe: a payload on a fixed joint (offset and turned 90° in yaw) moves the centre of
     mass off the base-link origin and gives the merged inertia a product term I_xz. Rotors are
     placed about the base-link origin, so hover trim is uneven. -->
<robot name="offset_body">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/>
    </inertial>
    <collision><geometry><box size="0.3 0.3 0.05"/></geometry></collision>
  </link>
  <link name="payload">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
    <collision><geometry><capsule radius="0.02" length="0.1"/></geometry></collision>
  </link>
  <joint name="payload_joint" type="fixed">
    <parent link="base_link"/><child link="payload"/>
    <origin xyz="0.1 0 -0.05" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="r1"/><link name="r2"/><link name="r3"/><link name="r4"/>
  <joint name="j1" type="fixed"><parent link="base_link"/><child link="r1"/><origin xyz="-0.15 -0.15 0.02"/></joint>
  <joint name="j2" type="fixed"><parent link="base_link"/><child link="r2"/><origin xyz="0.15 -0.15 0.02"/></joint>
  <joint name="j3" type="fixed"><parent link="base_link"/><child link="r3"/><origin xyz="0.15 0.15 0.02"/></joint>
  <joint name="j4" type="fixed"><parent link="base_link"/><child link="r4"/><origin xyz="-0.15 0.15 0.02"/></joint>
  <quadsim_rotor link="r1" number="1" spin="ccw" thrust_per_throttle_n="10.0" yaw_torque_per_throttle_nm="0.15" inflow_coeff_n_per_mps="-0.3"/>
  <quadsim_rotor link="r2" number="2" spin="cw"  thrust_per_throttle_n="10.0" yaw_torque_per_throttle_nm="0.15" inflow_coeff_n_per_mps="-0.3"/>
  <quadsim_rotor link="r3" number="3" spin="ccw" thrust_per_throttle_n="10.0" yaw_torque_per_throttle_nm="0.15" inflow_coeff_n_per_mps="-0.3"/>
  <quadsim_rotor link="r4" number="4" spin="cw"  thrust_per_throttle_n="10.0" yaw_torque_per_throttle_nm="0.15" inflow_coeff_n_per_mps="-0.3"/>
</robot>
