<?xml version="1.0"?>
<!-- Crazyflie 2.1 Brushless, with the parameters of the IDSIA nano-drone identification
     benchmark's physics model (Busetto et al., "Nonlinear System Identification Nano-drone
     Benchmark", arXiv 2512.14450; idsia-robotics/nanodrone-sysid-benchmark,
     identification/models.py, PhysQuadModel):
       - mass 0.045 kg; inertia diag(2.3951e-5, 2.3951e-5, 3.2347e-5) kg·m²;
       - rotors at (±0.0353, ±0.0353) m (its arm_length, the moment arm about x and y);
       - thrust k_t = 3.72e-8 N/(rad/s)²; yaw moment k_c = 7.74e-11 N·m/(rad/s)² (the paper's;
         the repository's code has 7.74e-12, and its yaw sign is the opposite of its data's).
     Its motors M1..M4 sit at (+x,-y), (-x,-y), (-x,+y), (+x,+y), as a Crazyflie's: quadsim's
     rotors 1..4 (rear right, counter-clockwise seen from above) are M2, M1, M4, M3. In the
     benchmark's data M1 and M3 turn the body about -z as they speed up: their reaction torque's
     sign s is -1 ("ccw" in quadsim's convention), M2's and M4's +1 ("cw").
     quadsim's form, at the top speed the benchmark's telemetry reaches (2500 rad/s):
     f_tδ = k_t ω_max² = 0.2325 N, τ_zδ = k_c ω_max² = 4.8375e-4 N·m. The benchmark measures
     the rotor speeds (DSHOT telemetry), so no motor lag is given: replayed, the measured speeds
     drive the model as they are. No inflow or rotor drag: the benchmark's model has none.
     Collision: a 90 x 90 x 25 mm box (an assumption, for the ground). -->
<robot name="crazyflie_brushless">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.045"/>
      <inertia ixx="2.3951e-5" ixy="0" ixz="0" iyy="2.3951e-5" iyz="0" izz="3.2347e-5"/>
    </inertial>
    <collision name="frame">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.09 0.025"/></geometry>
    </collision>
  </link>

  <link name="rotor1"/>
  <link name="rotor2"/>
  <link name="rotor3"/>
  <link name="rotor4"/>
  <joint name="rotor1_joint" type="fixed">
    <parent link="base_link"/><child link="rotor1"/>
    <origin xyz="-0.0353 -0.0353 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor2_joint" type="fixed">
    <parent link="base_link"/><child link="rotor2"/>
    <origin xyz="0.0353 -0.0353 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor3_joint" type="fixed">
    <parent link="base_link"/><child link="rotor3"/>
    <origin xyz="0.0353 0.0353 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor4_joint" type="fixed">
    <parent link="base_link"/><child link="rotor4"/>
    <origin xyz="-0.0353 0.0353 0" rpy="0 0 0"/>
  </joint>

  <quadsim_rotor link="rotor1" number="1" spin="cw"  thrust_per_throttle_n="0.2325" yaw_torque_per_throttle_nm="4.8375e-4" max_speed_radps="2500" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="rotor2" number="2" spin="ccw" thrust_per_throttle_n="0.2325" yaw_torque_per_throttle_nm="4.8375e-4" max_speed_radps="2500" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="rotor3" number="3" spin="cw"  thrust_per_throttle_n="0.2325" yaw_torque_per_throttle_nm="4.8375e-4" max_speed_radps="2500" inflow_coeff_n_per_mps="0"/>
  <quadsim_rotor link="rotor4" number="4" spin="ccw" thrust_per_throttle_n="0.2325" yaw_torque_per_throttle_nm="4.8375e-4" max_speed_radps="2500" inflow_coeff_n_per_mps="0"/>
</robot>
