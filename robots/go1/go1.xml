<!--
  A Unitree-Go1-class quadruped, written for this project from the public Go1
  specification: about 12.7 kg, hip offsets 0.1881 m x 0.04675 m, hip-to-thigh
  0.08 m, thigh and calf 0.213 m, joint ranges and torque limits of the Go1
  motors (23.7 N m hip/thigh, 35.55 N m knee).

  Collision: box trunk, capsule thighs and shanks (the shank capsule stops short
  of the foot, so a foot on the ground is not a shank contact), sphere feet. Hips
  are visual only (contype/conaffinity 0). Nothing collides with itself: robot geoms have
  conaffinity 0, so they only touch the terrain (contype 1, conaffinity 1).
  Actuator gains (kp, kv) are set from conf/robot/go1.yaml when the scene is built.
-->
<mujoco model="go1">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.01" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="35" kv="0.5" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-0.863 0.863"/>
      <position forcerange="-23.7 23.7"/>
    </default>
    <default class="thigh">
      <joint axis="0 1 0" range="-0.686 4.501"/>
      <position forcerange="-23.7 23.7"/>
    </default>
    <default class="calf">
      <joint axis="0 1 0" range="-2.818 -0.888"/>
      <position forcerange="-35.55 35.55"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.34">
      <freejoint name="root"/>
      <inertial pos="0.0112 0.0045 -0.0009" mass="5.204" diaginertia="0.0168 0.0630 0.0717"/>
      <geom name="trunk" class="collide" type="box" size="0.1881 0.04675 0.057" rgba="0.8 0.5 0.1 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="FR_hip" pos="0.1881 -0.04675 0">
        <inertial pos="-0.0054 0.0019 -0.0001" mass="0.680" diaginertia="0.00047 0.00082 0.00047"/>
        <joint name="FR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.0037 0.0222 -0.0327" mass="1.009" diaginertia="0.0055 0.0054 0.0011"/>
          <joint name="FR_thigh_joint" class="thigh"/>
          <geom name="FR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.0047 0 -0.1080" mass="0.135" diaginertia="0.0011 0.0011 0.00003"/>
            <joint name="FR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="FR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="FR_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6e-5 1.6e-5 1.6e-5"/>
              <geom name="FR_foot" class="collide" type="sphere" size="0.023" rgba="0.1 0.1 0.1 1"/>
              <site name="FR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.1881 0.04675 0">
        <inertial pos="-0.0054 -0.0019 -0.0001" mass="0.680" diaginertia="0.00047 0.00082 0.00047"/>
        <joint name="FL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="FL_thigh" pos="0 0.08 0">
          <inertial pos="-0.0037 -0.0222 -0.0327" mass="1.009" diaginertia="0.0055 0.0054 0.0011"/>
          <joint name="FL_thigh_joint" class="thigh"/>
          <geom name="FL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.0047 0 -0.1080" mass="0.135" diaginertia="0.0011 0.0011 0.00003"/>
            <joint name="FL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="FL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="FL_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6e-5 1.6e-5 1.6e-5"/>
              <geom name="FL_foot" class="collide" type="sphere" size="0.023" rgba="0.1 0.1 0.1 1"/>
              <site name="FL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.1881 -0.04675 0">
        <inertial pos="0.0054 0.0019 -0.0001" mass="0.680" diaginertia="0.00047 0.00082 0.00047"/>
        <joint name="RR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.0037 0.0222 -0.0327" mass="1.009" diaginertia="0.0055 0.0054 0.0011"/>
          <joint name="RR_thigh_joint" class="thigh"/>
          <geom name="RR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.0047 0 -0.1080" mass="0.135" diaginertia="0.0011 0.0011 0.00003"/>
            <joint name="RR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="RR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="RR_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6e-5 1.6e-5 1.6e-5"/>
              <geom name="RR_foot" class="collide" type="sphere" size="0.023" rgba="0.1 0.1 0.1 1"/>
              <site name="RR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.1881 0.04675 0">
        <inertial pos="0.0054 -0.0019 -0.0001" mass="0.680" diaginertia="0.00047 0.00082 0.00047"/>
        <joint name="RL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" euler="1.5708 0 0"/>
        <body name="RL_thigh" pos="0 0.08 0">
          <inertial pos="-0.0037 -0.0222 -0.0327" mass="1.009" diaginertia="0.0055 0.0054 0.0011"/>
          <joint name="RL_thigh_joint" class="thigh"/>
          <geom name="RL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.0047 0 -0.1080" mass="0.135" diaginertia="0.0011 0.0011 0.00003"/>
            <joint name="RL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="RL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="RL_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6e-5 1.6e-5 1.6e-5"/>
              <geom name="RL_foot" class="collide" type="sphere" size="0.023" rgba="0.1 0.1 0.1 1"/>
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
