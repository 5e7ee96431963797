<!--
  A Unitree-AlienGo-class quadruped (seed 002's robot), written for this project from the public
  AlienGo specification: about 20.6 kg; trunk 0.647 x 0.15 x 0.112 m; hip joints at (+-0.2399, +-0.051) m, hip
  to thigh 0.083 m; thigh and calf 0.25 m; AlienGo joint ranges; 44 N m hip and thigh, 55 N m knee.
  Collision: box trunk, capsule thighs and shanks (the shank capsule stops short of the foot), sphere feet;
  hips visual only. Robot geoms have conaffinity 0: they touch the terrain only, never each other.
  Actuator gains (kp, kv) are set from conf/robot/aliengo.yaml when the scene is built.
  Generated once from the numbers above, then kept as plain MJCF.
-->
<mujoco model="aliengo">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.01" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="40" kv="1" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-1.222 1.222"/>
      <position forcerange="-44 44"/>
    </default>
    <default class="thigh">
      <joint axis="0 1 0" range="-3.14 3.14"/>
      <position forcerange="-44 44"/>
    </default>
    <default class="calf">
      <joint axis="0 1 0" range="-2.775 -0.646"/>
      <position forcerange="-55 55"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.44">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="9.042" diaginertia="0.0264057 0.324874 0.332376"/>
      <geom name="trunk" class="collide" type="box" size="0.3235 0.075 0.056" rgba="0.8 0.5 0.1 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="FR_hip" pos="0.2399 -0.051 0">
        <inertial pos="0 -0.0415 0" mass="1.993" diaginertia="0.0015944 0.00186013 0.00186013"/>
        <joint name="FR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FR_thigh" pos="0 -0.083 0">
          <inertial pos="0 0 -0.125" mass="0.639" diaginertia="0.00340544 0.00340544 0.000154638"/>
          <joint name="FR_thigh_joint" class="thigh"/>
          <geom name="FR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.225" size="0.022"/>
          <body name="FR_calf" pos="0 0 -0.25">
            <inertial pos="0 0 -0.125" mass="0.207" diaginertia="0.00108827 0.00108827 2.0286e-05"/>
            <joint name="FR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.2235" size="0.014"/>
            <geom name="FR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.1917" size="0.014"/>
            <body name="FR_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
              <geom name="FR_foot" class="collide" type="sphere" size="0.0265" rgba="0.1 0.1 0.1 1"/>
              <site name="FR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.2399 0.051 0">
        <inertial pos="0 0.0415 0" mass="1.993" diaginertia="0.0015944 0.00186013 0.00186013"/>
        <joint name="FL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FL_thigh" pos="0 0.083 0">
          <inertial pos="0 0 -0.125" mass="0.639" diaginertia="0.00340544 0.00340544 0.000154638"/>
          <joint name="FL_thigh_joint" class="thigh"/>
          <geom name="FL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.225" size="0.022"/>
          <body name="FL_calf" pos="0 0 -0.25">
            <inertial pos="0 0 -0.125" mass="0.207" diaginertia="0.00108827 0.00108827 2.0286e-05"/>
            <joint name="FL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.2235" size="0.014"/>
            <geom name="FL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.1917" size="0.014"/>
            <body name="FL_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
              <geom name="FL_foot" class="collide" type="sphere" size="0.0265" rgba="0.1 0.1 0.1 1"/>
              <site name="FL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.2399 -0.051 0">
        <inertial pos="0 -0.0415 0" mass="1.993" diaginertia="0.0015944 0.00186013 0.00186013"/>
        <joint name="RR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RR_thigh" pos="0 -0.083 0">
          <inertial pos="0 0 -0.125" mass="0.639" diaginertia="0.00340544 0.00340544 0.000154638"/>
          <joint name="RR_thigh_joint" class="thigh"/>
          <geom name="RR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.225" size="0.022"/>
          <body name="RR_calf" pos="0 0 -0.25">
            <inertial pos="0 0 -0.125" mass="0.207" diaginertia="0.00108827 0.00108827 2.0286e-05"/>
            <joint name="RR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.2235" size="0.014"/>
            <geom name="RR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.1917" size="0.014"/>
            <body name="RR_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
              <geom name="RR_foot" class="collide" type="sphere" size="0.0265" rgba="0.1 0.1 0.1 1"/>
              <site name="RR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.2399 0.051 0">
        <inertial pos="0 0.0415 0" mass="1.993" diaginertia="0.0015944 0.00186013 0.00186013"/>
        <joint name="RL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RL_thigh" pos="0 0.083 0">
          <inertial pos="0 0 -0.125" mass="0.639" diaginertia="0.00340544 0.00340544 0.000154638"/>
          <joint name="RL_thigh_joint" class="thigh"/>
          <geom name="RL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.225" size="0.022"/>
          <body name="RL_calf" pos="0 0 -0.25">
            <inertial pos="0 0 -0.125" mass="0.207" diaginertia="0.00108827 0.00108827 2.0286e-05"/>
            <joint name="RL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.2235" size="0.014"/>
            <geom name="RL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.1917" size="0.014"/>
            <body name="RL_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
              <geom name="RL_foot" class="collide" type="sphere" size="0.0265" rgba="0.1 0.1 0.1 1"/>
              <site name="RL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

    </body>
  </worldbody>

  <actuator>
    <position name="FR_hip" joint="FR_hip_joint" class="hip"/>
    <position name="FR_thigh" joint="FR_thigh_joint" class="thigh"/>
    <position name="FR_calf" joint="FR_calf_joint" class="calf"/>
    <position name="FL_hip" joint="FL_hip_joint" class="hip"/>
    <position name="FL_thigh" joint="FL_thigh_joint" class="thigh"/>
    <position name="FL_calf" joint="FL_calf_joint" class="calf"/>
    <position name="RR_hip" joint="RR_hip_joint" class="hip"/>
    <position name="RR_thigh" joint="RR_thigh_joint" class="thigh"/>
    <position name="RR_calf" joint="RR_calf_joint" class="calf"/>
    <position name="RL_hip" joint="RL_hip_joint" class="hip"/>
    <position name="RL_thigh" joint="RL_thigh_joint" class="thigh"/>
    <position name="RL_calf" joint="RL_calf_joint" class="calf"/>
  </actuator>
</mujoco>
