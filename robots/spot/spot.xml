<!--
  A Boston-Dynamics-Spot-class quadruped (seed 004's robot), written for this project from Spot's public
  specification: about 32.7 kg; body 1.1 x 0.5 x 0.19 m envelope (collision box 0.85 x 0.24 x 0.19 m);
  hip joints at (+-0.29785, +-0.055) m, hip to upper leg 0.110945 m; upper leg 0.32 m, lower leg 0.33 m;
  Spot joint ranges; 45 N m hip x/y, 115 N m knee.
  Collision: box trunk, capsule thighs and shanks (the shank capsule stops short of the foot), sphere feet;
  hips visual only. Robot geoms have conaffinity 0: they touch the terrain only, never each other.
  Actuator gains (kp, kv) are set from conf/robot/spot.yaml when the scene is built.
  Generated once from the numbers above, then kept as plain MJCF.
-->
<mujoco model="spot">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.02" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="60" kv="1.5" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-0.785 0.785"/>
      <position forcerange="-45 45"/>
    </default>
    <default class="thigh">
      <joint axis="0 1 0" range="-0.898 2.295"/>
      <position forcerange="-45 45"/>
    </default>
    <default class="calf">
      <joint axis="0 1 0" range="-2.793 -0.255"/>
      <position forcerange="-115 115"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="body" pos="0 0 0.55">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="15.05" diaginertia="0.117515 0.951411 0.978375"/>
      <geom name="body" class="collide" type="box" size="0.425 0.12 0.095" rgba="0.8 0.5 0.1 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="FR_hip" pos="0.29785 -0.055 0">
        <inertial pos="0 -0.0554725 0" mass="1.68" diaginertia="0.001344 0.001568 0.001568"/>
        <joint name="FR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.05 0.02" euler="1.5708 0 0"/>
        <body name="FR_upper_leg" pos="0 -0.110945 0">
          <inertial pos="0 0 -0.16" mass="2.34" diaginertia="0.0206846 0.0206846 0.00143325"/>
          <joint name="FR_upper_leg_joint" class="thigh"/>
          <geom name="FR_upper_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.288" size="0.035"/>
          <body name="FR_lower_leg" pos="0 0 -0.32">
            <inertial pos="0 0 -0.165" mass="0.35" diaginertia="0.0032046 0.0032046 5.67e-05"/>
            <joint name="FR_lower_leg_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.018"/>
            <geom name="FR_lower_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.264" size="0.018"/>
            <body name="FR_foot" pos="0 0 -0.33">
              <inertial pos="0 0 0" mass="0.05" diaginertia="1.8e-05 1.8e-05 1.8e-05"/>
              <geom name="FR_foot" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="FR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.29785 0.055 0">
        <inertial pos="0 0.0554725 0" mass="1.68" diaginertia="0.001344 0.001568 0.001568"/>
        <joint name="FL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.05 0.02" euler="1.5708 0 0"/>
        <body name="FL_upper_leg" pos="0 0.110945 0">
          <inertial pos="0 0 -0.16" mass="2.34" diaginertia="0.0206846 0.0206846 0.00143325"/>
          <joint name="FL_upper_leg_joint" class="thigh"/>
          <geom name="FL_upper_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.288" size="0.035"/>
          <body name="FL_lower_leg" pos="0 0 -0.32">
            <inertial pos="0 0 -0.165" mass="0.35" diaginertia="0.0032046 0.0032046 5.67e-05"/>
            <joint name="FL_lower_leg_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.018"/>
            <geom name="FL_lower_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.264" size="0.018"/>
            <body name="FL_foot" pos="0 0 -0.33">
              <inertial pos="0 0 0" mass="0.05" diaginertia="1.8e-05 1.8e-05 1.8e-05"/>
              <geom name="FL_foot" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="FL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.29785 -0.055 0">
        <inertial pos="0 -0.0554725 0" mass="1.68" diaginertia="0.001344 0.001568 0.001568"/>
        <joint name="RR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.05 0.02" euler="1.5708 0 0"/>
        <body name="RR_upper_leg" pos="0 -0.110945 0">
          <inertial pos="0 0 -0.16" mass="2.34" diaginertia="0.0206846 0.0206846 0.00143325"/>
          <joint name="RR_upper_leg_joint" class="thigh"/>
          <geom name="RR_upper_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.288" size="0.035"/>
          <body name="RR_lower_leg" pos="0 0 -0.32">
            <inertial pos="0 0 -0.165" mass="0.35" diaginertia="0.0032046 0.0032046 5.67e-05"/>
            <joint name="RR_lower_leg_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.018"/>
            <geom name="RR_lower_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.264" size="0.018"/>
            <body name="RR_foot" pos="0 0 -0.33">
              <inertial pos="0 0 0" mass="0.05" diaginertia="1.8e-05 1.8e-05 1.8e-05"/>
              <geom name="RR_foot" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="RR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.29785 0.055 0">
        <inertial pos="0 0.0554725 0" mass="1.68" diaginertia="0.001344 0.001568 0.001568"/>
        <joint name="RL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.05 0.02" euler="1.5708 0 0"/>
        <body name="RL_upper_leg" pos="0 0.110945 0">
          <inertial pos="0 0 -0.16" mass="2.34" diaginertia="0.0206846 0.0206846 0.00143325"/>
          <joint name="RL_upper_leg_joint" class="thigh"/>
          <geom name="RL_upper_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.288" size="0.035"/>
          <body name="RL_lower_leg" pos="0 0 -0.32">
            <inertial pos="0 0 -0.165" mass="0.35" diaginertia="0.0032046 0.0032046 5.67e-05"/>
            <joint name="RL_lower_leg_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.018"/>
            <geom name="RL_lower_leg" class="collide" type="capsule" fromto="0 0 0 0 0 -0.264" size="0.018"/>
            <body name="RL_foot" pos="0 0 -0.33">
              <inertial pos="0 0 0" mass="0.05" diaginertia="1.8e-05 1.8e-05 1.8e-05"/>
              <geom name="RL_foot" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="RL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

    </body>
  </worldbody>

  <actuator>
    <position name="FR_hip" joint="FR_hip_joint" class="hip"/>
    <position name="FR_upper_leg" joint="FR_upper_leg_joint" class="thigh"/>
    <position name="FR_lower_leg" joint="FR_lower_leg_joint" class="calf"/>
    <position name="FL_hip" joint="FL_hip_joint" class="hip"/>
    <position name="FL_upper_leg" joint="FL_upper_leg_joint" class="thigh"/>
    <position name="FL_lower_leg" joint="FL_lower_leg_joint" class="calf"/>
    <position name="RR_hip" joint="RR_hip_joint" class="hip"/>
    <position name="RR_upper_leg" joint="RR_upper_leg_joint" class="thigh"/>
    <position name="RR_lower_leg" joint="RR_lower_leg_joint" class="calf"/>
    <position name="RL_hip" joint="RL_hip_joint" class="hip"/>
    <position name="RL_upper_leg" joint="RL_upper_leg_joint" class="thigh"/>
    <position name="RL_lower_leg" joint="RL_lower_leg_joint" class="calf"/>
  </actuator>
</mujoco>
