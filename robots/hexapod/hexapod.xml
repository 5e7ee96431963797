<!--
  An 18-servo hexapod sized like seed 003's robot (Nextro, hobby servos), written for this project: a
  0.2 x 0.14 x 0.04 m body of 1.0 kg with six legs on its rim (front and rear at +-45 deg from the
  sides, middle straight out); per leg a coxa (yaw, 0.045 m), femur (pitch, 0.075 m) and tibia (pitch,
  0.11 m), 0.15 kg; 1.9 kg in all. Every joint a hobby servo: 1.2 N m stall torque, +-1.2 rad coxa,
  +-1.6 rad femur, tibia -0.5..2.5 rad. Leg frames point outwards: a positive femur or tibia angle
  moves the foot down.
  Collision: box body, capsule femurs and tibias (the tibia capsule stops short of the foot), sphere
  feet. Robot geoms have conaffinity 0: they touch the terrain only.
  Generated once from the numbers above, then kept as plain MJCF.
-->
<mujoco model="hexapod">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.002" damping="0.0" frictionloss="0.005"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="6" kv="0.08" inheritrange="0" forcerange="-1.2 1.2"/>
    <default class="coxa">
      <joint axis="0 0 1" range="-1.2 1.2"/>
    </default>
    <default class="femur">
      <joint axis="0 1 0" range="-1.6 1.6"/>
    </default>
    <default class="tibia">
      <joint axis="0 1 0" range="-0.5 2.5"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="body" pos="0 0 0.14">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.00176667 0.00346667 0.00496667"/>
      <geom name="body" class="collide" type="box" size="0.1 0.07 0.02" rgba="0.2 0.45 0.8 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="L1_coxa" pos="0.09 0.06 0" quat="0.92388 0 0 0.382683">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="L1_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="L1_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="L1_femur_joint" class="femur"/>
          <geom name="L1_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="L1_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="L1_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="L1_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="L1_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="L1_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="L1_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="L2_coxa" pos="0 0.07 0" quat="0.707107 0 0 0.707107">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="L2_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="L2_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="L2_femur_joint" class="femur"/>
          <geom name="L2_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="L2_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="L2_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="L2_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="L2_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="L2_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="L2_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="L3_coxa" pos="-0.09 0.06 0" quat="0.382683 0 0 0.92388">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="L3_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="L3_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="L3_femur_joint" class="femur"/>
          <geom name="L3_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="L3_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="L3_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="L3_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="L3_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="L3_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="L3_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="R1_coxa" pos="0.09 -0.06 0" quat="0.92388 0 0 -0.382683">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="R1_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="R1_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="R1_femur_joint" class="femur"/>
          <geom name="R1_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="R1_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="R1_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="R1_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="R1_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="R1_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="R1_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="R2_coxa" pos="0 -0.07 0" quat="0.707107 0 0 -0.707107">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="R2_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="R2_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="R2_femur_joint" class="femur"/>
          <geom name="R2_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="R2_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="R2_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="R2_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="R2_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="R2_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="R2_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="R3_coxa" pos="-0.09 -0.06 0" quat="0.382683 0 0 -0.92388">
        <inertial pos="0.0225 0 0" mass="0.06" diaginertia="2e-5 2e-5 2e-5"/>
        <joint name="R3_coxa_joint" class="coxa"/>
        <geom type="box" size="0.0225 0.012 0.015" pos="0.0225 0 0"/>
        <body name="R3_femur" pos="0.045 0 0">
          <inertial pos="0.0375 0 0" mass="0.06" diaginertia="1e-5 4e-5 4e-5"/>
          <joint name="R3_femur_joint" class="femur"/>
          <geom name="R3_femur" class="collide" type="capsule" fromto="0 0 0 0.075 0 0" size="0.01"/>
          <body name="R3_tibia" pos="0.075 0 0">
            <inertial pos="0.055 0 0" mass="0.03" diaginertia="5e-6 3e-5 3e-5"/>
            <joint name="R3_tibia_joint" class="tibia"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.007"/>
            <geom name="R3_tibia" class="collide" type="capsule" fromto="0 0 0 0.085 0 0" size="0.007"/>
            <body name="R3_foot" pos="0.11 0 0">
              <inertial pos="0 0 0" mass="0.005" diaginertia="2e-7 2e-7 2e-7"/>
              <geom name="R3_foot" class="collide" type="sphere" size="0.01" rgba="0.1 0.1 0.1 1"/>
              <site name="R3_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

    </body>
  </worldbody>

  <actuator>
    <position name="L1_coxa" joint="L1_coxa_joint" class="coxa"/>
    <position name="L1_femur" joint="L1_femur_joint" class="femur"/>
    <position name="L1_tibia" joint="L1_tibia_joint" class="tibia"/>
    <position name="L2_coxa" joint="L2_coxa_joint" class="coxa"/>
    <position name="L2_femur" joint="L2_femur_joint" class="femur"/>
    <position name="L2_tibia" joint="L2_tibia_joint" class="tibia"/>
    <position name="L3_coxa" joint="L3_coxa_joint" class="coxa"/>
    <position name="L3_femur" joint="L3_femur_joint" class="femur"/>
    <position name="L3_tibia" joint="L3_tibia_joint" class="tibia"/>
    <position name="R1_coxa" joint="R1_coxa_joint" class="coxa"/>
    <position name="R1_femur" joint="R1_femur_joint" class="femur"/>
    <position name="R1_tibia" joint="R1_tibia_joint" class="tibia"/>
    <position name="R2_coxa" joint="R2_coxa_joint" class="coxa"/>
    <position name="R2_femur" joint="R2_femur_joint" class="femur"/>
    <position name="R2_tibia" joint="R2_tibia_joint" class="tibia"/>
    <position name="R3_coxa" joint="R3_coxa_joint" class="coxa"/>
    <position name="R3_femur" joint="R3_femur_joint" class="femur"/>
    <position name="R3_tibia" joint="R3_tibia_joint" class="tibia"/>
  </actuator>
</mujoco>
