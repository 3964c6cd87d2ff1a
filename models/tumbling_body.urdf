<?xml version="1.0"?>
<!-- Test airframe for torque-free motion: distinct principal moments (I_x < I_y < I_z) and
     rotors with no inflow term, so at zero throttle no force or torque acts but gravity. -->
<robot name="tumbling_body">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <link name="r1"/><link name="r2"/><link name="r3"/><link name="r4"/>
  <joint name="j1" type="fixed"><parent link="base_link"/><child link="r1"/><origin xyz="-0.1 -0.1 0"/></joint>
  <joint name="j2" type="fixed"><parent link="base_link"/><child link="r2"/><origin xyz="0.1 -0.1 0"/></joint>
  <joint name="j3" type="fixed"><parent link="base_link"/><child link="r3"/><origin xyz="0.1 0.1 0"/></joint>
  <joint name="j4" type="fixed"><parent link="base_link"/><child link="r4"/><origin xyz="-0.1 0.1 0"/></joint>
  <quadsim_rotor link="r1" number="1" spin="ccw" thrust_per_throttle_n="5.0" yaw_torque_per_throttle_nm="0.1" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="r2" number="2" spin="cw"  thrust_per_throttle_n="5.0" yaw_torque_per_throttle_nm="0.1" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="r3" number="3" spin="ccw" thrust_per_throttle_n="5.0" yaw_torque_per_throttle_nm="0.1" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="r4" number="4" spin="cw"  thrust_per_throttle_n="5.0" yaw_torque_per_throttle_nm="0.1" inflow_coeff_n_per_mps="0"/>
</robot>
