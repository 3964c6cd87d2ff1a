<?xml version="1.0"?>
<!-- The quadsim reference airframe with quadratic body drag added (the last element); the rest
     is models/quadrotor.urdf unchanged: reference airframe (docs/model-notes.md, "Reference airframe").
     Body frame: x forward, y left, z up; origin at the centre of mass; rotor plane through it.
     Rotor numbering and yaw signs of eqs 33-35:
       1 rear right  (-0.16, -0.12)  s = -1 (spins ccw seen from above)
       2 front right (+0.16, -0.12)  s = +1 (cw)
       3 front left  (+0.16, +0.12)  s = -1 (ccw)
       4 rear left   (-0.16, +0.12)  s = +1 (cw)
     radius_m = 0.1 is not in the model notes: it is used only by the optional ground effect. -->
<robot name="quadsim_reference_drag">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0105" ixy="0" ixz="0" iyy="0.0175" iyz="0" izz="0.026"/>
    </inertial>
    <collision name="body">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.24 0.18 0.05"/></geometry>
    </collision>
    <collision name="foot_front_left">
      <origin xyz="0.10 0.08 -0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="foot_front_right">
      <origin xyz="0.10 -0.08 -0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="foot_rear_left">
      <origin xyz="-0.10 0.08 -0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="foot_rear_right">
      <origin xyz="-0.10 -0.08 -0.10" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>

  <link name="rotor1"/>
  <link name="rotor2"/>
  <link name="rotor3"/>
  <link name="rotor4"/>
  <joint name="rotor1_joint" type="fixed">
    <parent link="base_link"/><child link="rotor1"/>
    <origin xyz="-0.16 -0.12 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor2_joint" type="fixed">
    <parent link="base_link"/><child link="rotor2"/>
    <origin xyz="0.16 -0.12 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor3_joint" type="fixed">
    <parent link="base_link"/><child link="rotor3"/>
    <origin xyz="0.16 0.12 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor4_joint" type="fixed">
    <parent link="base_link"/><child link="rotor4"/>
    <origin xyz="-0.16 0.12 0" rpy="0 0 0"/>
  </joint>

  <quadsim_rotor link="rotor1" number="1" spin="ccw" thrust_per_throttle_n="8.0" yaw_torque_per_throttle_nm="0.128" inflow_coeff_n_per_mps="-0.25" radius_m="0.1"/>
  <quadsim_rotor link="rotor2" number="2" spin="cw"  thrust_per_throttle_n="8.0" yaw_torque_per_throttle_nm="0.128" inflow_coeff_n_per_mps="-0.25" radius_m="0.1"/>
  <quadsim_rotor link="rotor3" number="3" spin="ccw" thrust_per_throttle_n="8.0" yaw_torque_per_throttle_nm="0.128" inflow_coeff_n_per_mps="-0.25" radius_m="0.1"/>
  <quadsim_rotor link="rotor4" number="4" spin="cw"  thrust_per_throttle_n="8.0" yaw_torque_per_throttle_nm="0.128" inflow_coeff_n_per_mps="-0.25" radius_m="0.1"/>
  <!-- Quadratic body drag, body axes, at the centre of mass: D = -|v_air| diag(c) v_air.
       Assumed for the reference airframe (not in the paper or the model notes): a 0.24 x 0.18 m
       body with c = ½ ρ C_D A, ρ = 1.2 kg/m³, C_D ≈ 1, A = 0.05 m² side-on and 0.1 m² from
       below gives about 0.03 and 0.06 N/(m/s)²; rounded up to include the arms. -->
  <quadsim_body_drag coeff_n_per_mps2="0.05 0.05 0.1"/>
</robot>
