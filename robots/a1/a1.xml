<!--
  A Unitree-A1-class quadruped (seed 001's robot), written for this project from the public A1
  specification: about 12.5 kg; trunk 0.267 x 0.194 x 0.114 m; hip joints at (+-0.183, +-0.047) m, hip to
  thigh 0.0838 m; thigh and calf 0.2 m; A1 joint ranges; 33.5 N m on every joint (seed 001 Table 2 randomizes
  it in [28.5, 33.5]).
  Collision: box trunk, capsule thighs and shanks (the shank capsule stops short of the foot), sphere feet;
  hips visual only. Robot geoms have conaffinity 0: they touch the terrain only, never each other.
  Actuator gains (kp, kv) are set from conf/robot/a1.yaml when the scene is built.
  Generated once from the numbers above, then kept as plain MJCF.
-->
<mujoco model="a1">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.01" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="20" kv="0.5" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-0.802 0.802"/>
      <position forcerange="-33.5 33.5"/>
    </default>
    <default class="thigh">
      <joint axis="0 1 0" range="-1.047 4.189"/>
      <position forcerange="-33.5 33.5"/>
    </default>
    <default class="calf">
      <joint axis="0 1 0" range="-2.697 -0.916"/>
      <position forcerange="-33.5 33.5"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.35">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="4.713" diaginertia="0.0198857 0.0331029 0.0427803"/>
      <geom name="trunk" class="collide" type="box" size="0.1335 0.097 0.057" rgba="0.8 0.5 0.1 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="FR_hip" pos="0.183 -0.047 0">
        <inertial pos="0 -0.0419 0" mass="0.696" diaginertia="0.0005568 0.0006496 0.0006496"/>
        <joint name="FR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FR_thigh" pos="0 -0.0838 0">
          <inertial pos="0 0 -0.1" mass="1.013" diaginertia="0.00347797 0.00347797 0.0002026"/>
          <joint name="FR_thigh_joint" class="thigh"/>
          <geom name="FR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <body name="FR_calf" pos="0 0 -0.2">
            <inertial pos="0 0 -0.1" mass="0.166" diaginertia="0.000560347 0.000560347 1.4027e-05"/>
            <joint name="FR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.013"/>
            <geom name="FR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.156" size="0.013"/>
            <body name="FR_foot" pos="0 0 -0.2">
              <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              <geom name="FR_foot" class="collide" type="sphere" size="0.02" rgba="0.1 0.1 0.1 1"/>
              <site name="FR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.183 0.047 0">
        <inertial pos="0 0.0419 0" mass="0.696" diaginertia="0.0005568 0.0006496 0.0006496"/>
        <joint name="FL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FL_thigh" pos="0 0.0838 0">
          <inertial pos="0 0 -0.1" mass="1.013" diaginertia="0.00347797 0.00347797 0.0002026"/>
          <joint name="FL_thigh_joint" class="thigh"/>
          <geom name="FL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <body name="FL_calf" pos="0 0 -0.2">
            <inertial pos="0 0 -0.1" mass="0.166" diaginertia="0.000560347 0.000560347 1.4027e-05"/>
            <joint name="FL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.013"/>
            <geom name="FL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.156" size="0.013"/>
            <body name="FL_foot" pos="0 0 -0.2">
              <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              <geom name="FL_foot" class="collide" type="sphere" size="0.02" rgba="0.1 0.1 0.1 1"/>
              <site name="FL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.183 -0.047 0">
        <inertial pos="0 -0.0419 0" mass="0.696" diaginertia="0.0005568 0.0006496 0.0006496"/>
        <joint name="RR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RR_thigh" pos="0 -0.0838 0">
          <inertial pos="0 0 -0.1" mass="1.013" diaginertia="0.00347797 0.00347797 0.0002026"/>
          <joint name="RR_thigh_joint" class="thigh"/>
          <geom name="RR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <body name="RR_calf" pos="0 0 -0.2">
            <inertial pos="0 0 -0.1" mass="0.166" diaginertia="0.000560347 0.000560347 1.4027e-05"/>
            <joint name="RR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.013"/>
            <geom name="RR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.156" size="0.013"/>
            <body name="RR_foot" pos="0 0 -0.2">
              <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              <geom name="RR_foot" class="collide" type="sphere" size="0.02" rgba="0.1 0.1 0.1 1"/>
              <site name="RR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.183 0.047 0">
        <inertial pos="0 0.0419 0" mass="0.696" diaginertia="0.0005568 0.0006496 0.0006496"/>
        <joint name="RL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RL_thigh" pos="0 0.0838 0">
          <inertial pos="0 0 -0.1" mass="1.013" diaginertia="0.00347797 0.00347797 0.0002026"/>
          <joint name="RL_thigh_joint" class="thigh"/>
          <geom name="RL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.18" size="0.02"/>
          <body name="RL_calf" pos="0 0 -0.2">
            <inertial pos="0 0 -0.1" mass="0.166" diaginertia="0.000560347 0.000560347 1.4027e-05"/>
            <joint name="RL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.18" size="0.013"/>
            <geom name="RL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.156" size="0.013"/>
            <body name="RL_foot" pos="0 0 -0.2">
              <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              <geom name="RL_foot" class="collide" type="sphere" size="0.02" rgba="0.1 0.1 0.1 1"/>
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
