<?xml version="1.0"?>
<!-- Crazyflie 2.x, with the parameters RotorPy publishes (spencerfolk/rotorpy,
     rotorpy/vehicles/crazyflie_params.py), which cite:
       - J. Förster, "System Identification of the Crazyflie 2.0 Nano Quadrocopter", ETH Zürich,
         2015: thrust coefficient k_eta = 2.3e-8 N/(rad/s)², yaw moment k_m = 7.8e-10 N·m/(rad/s)²;
       - bitcraze.io, "Measuring propeller RPM, part 3" (2015) and the Bitcraze wiki's thrust
         investigations: maximum rotor speed 2500 rad/s.
     RotorPy's values also used here: mass 0.03 kg; inertia 1.43e-5, 1.43e-5 kg·m² about x and y; arm
     0.043 m in an X; rotor drag k_d = 1.02506e-6 kg/rad; induced inflow k_z = 7.553e-7 kg/rad;
     no body drag, no flapping; motor response time τ_m = 0.072 s (RotorPy's tau_m, the first-order
     lag ω̇ = (ω_cmd - ω)/τ_m of its multirotor.py, the same both ways).
     quadsim's form: full-throttle thrust f_tδ = k_eta ω_max² = 0.14375 N, torque
     τ_zδ = k_m ω_max² = 4.875e-3 N·m, thrust f_tδ (ω/ω_max)² at ω = ω_max √δ.
     Numbering (quadsim, rotor 1 rear right, counter-clockwise seen from above) against RotorPy's
     r1..r4 at d (±0.7071, ±0.7071, 0): quadsim 1 = RotorPy r3 (-,-), 2 = r2 (+,-), 3 = r1 (+,+),
     4 = r4 (-,+). RotorPy's rotor_directions [1, -1, 1, -1] are the signs of each rotor's
     reaction torque about +z, quadsim's s_i: rotors r1 and r3 (quadsim 3 and 1) have s = +1
     ("cw" in quadsim's convention), r2 and r4 (quadsim 2 and 4) s = -1 ("ccw").
     One value differs: RotorPy's I_zz = 2.89e-5 kg·m² exceeds I_xx + I_yy = 2.86e-5 by 1%, which no
     rigid body can have (the triangle inequality of principal moments; quadsim refuses it), so
     I_zz = 2.86e-5 here, the limit of a flat body.
     Collision: a 65 x 65 x 20 mm box for the frame and battery (an assumption, for the ground).
     Command map, for flight logs (quadsim's pwm_thrust_coeffs_n, pwm_full_scale): a rotor's thrust
     from its logged PWM and the battery voltage, in Bitcraze's form for the Crazyflie 2.1 with its
     legacy propellers (crazyflie-firmware, src/platform/interface/platform_defaults_cf2.h,
     VMOTOR2THRUST0..3, CONFIG_CRAZYFLIE_LEGACY_PROPELLERS; the blog post "Keeping thrust
     consistent as the battery drains", bitcraze.io, 2025-10): the motor sees
     v = v_bat PWM / 65535 volts, and thrust = c0 + c1 v + c2 v² + c3 v³ N. The throttle the
     models use is that thrust over f_tδ = 0.14375 N. -->
<robot name="crazyflie">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.43e-5" ixy="0" ixz="0" iyy="1.43e-5" iyz="0" izz="2.86e-5"/>
    </inertial>
    <collision name="frame">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.065 0.065 0.02"/></geometry>
    </collision>
  </link>

  <link name="rotor1"/>
  <link name="rotor2"/>
  <link name="rotor3"/>
  <link name="rotor4"/>
  <!-- 0.043 m × 0.70710678118 = 0.030405591591 m along each axis. -->
  <joint name="rotor1_joint" type="fixed">
    <parent link="base_link"/><child link="rotor1"/>
    <origin xyz="-0.030405591591 -0.030405591591 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor2_joint" type="fixed">
    <parent link="base_link"/><child link="rotor2"/>
    <origin xyz="0.030405591591 -0.030405591591 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor3_joint" type="fixed">
    <parent link="base_link"/><child link="rotor3"/>
    <origin xyz="0.030405591591 0.030405591591 0" rpy="0 0 0"/>
  </joint>
  <joint name="rotor4_joint" type="fixed">
    <parent link="base_link"/><child link="rotor4"/>
    <origin xyz="-0.030405591591 0.030405591591 0" rpy="0 0 0"/>
  </joint>

  <quadsim_rotor link="rotor1" number="1" spin="cw"  thrust_per_throttle_n="0.14375" yaw_torque_per_throttle_nm="4.875e-3" max_speed_radps="2500" inflow_coeff_kg_per_rad="7.553e-7" rotor_drag_coeff_kg_per_rad="1.02506e-6" motor_time_constant_s="0.072"
                 pwm_thrust_coeffs_n="-0.014830744918356092 0.04724465241828281 -0.01847364358025878 0.005960923942142" pwm_full_scale="65535"/>
  <quadsim_rotor link="rotor2" number="2" spin="ccw" thrust_per_throttle_n="0.14375" yaw_torque_per_throttle_nm="4.875e-3" max_speed_radps="2500" inflow_coeff_kg_per_rad="7.553e-7" rotor_drag_coeff_kg_per_rad="1.02506e-6" motor_time_constant_s="0.072"
                 pwm_thrust_coeffs_n="-0.014830744918356092 0.04724465241828281 -0.01847364358025878 0.005960923942142" pwm_full_scale="65535"/>
  <quadsim_rotor link="rotor3" number="3" spin="cw"  thrust_per_throttle_n="0.14375" yaw_torque_per_throttle_nm="4.875e-3" max_speed_radps="2500" inflow_coeff_kg_per_rad="7.553e-7" rotor_drag_coeff_kg_per_rad="1.02506e-6" motor_time_constant_s="0.072"
                 pwm_thrust_coeffs_n="-0.014830744918356092 0.04724465241828281 -0.01847364358025878 0.005960923942142" pwm_full_scale="65535"/>
  <quadsim_rotor link="rotor4" number="4" spin="ccw" thrust_per_throttle_n="0.14375" yaw_torque_per_throttle_nm="4.875e-3" max_speed_radps="2500" inflow_coeff_kg_per_rad="7.553e-7" rotor_drag_coeff_kg_per_rad="1.02506e-6" motor_time_constant_s="0.072"
                 pwm_thrust_coeffs_n="-0.014830744918356092 0.04724465241828281 -0.01847364358025878 0.005960923942142" pwm_full_scale="65535"/>
</robot>
