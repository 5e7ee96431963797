<!--
  A Unitree-Go2-class quadruped, written for this project from Unitree's published
  Go2 numbers: the go2_description URDF in unitreerobotics/unitree_ros (link masses,
  centres of mass, inertias, joint origins, ranges, torque and velocity limits) and
  Unitree's Go2 specification (about 15 kg with battery, knee torque about 45 N m).

  Where each number comes from:
  - trunk: mass 6.921 kg, centre of mass (0.021112, 0, -0.005366) m and the diagonal
    of the URDF's base inertia (its products, all below 1.5e-3 kg m^2, are dropped);
    collision box 0.3762 x 0.0935 x 0.114 m (the URDF's base box); the head cylinder
    (r 0.05 m, 0.09 m long, at x 0.285 m) and lower-head sphere (r 0.047 m at
    x 0.293 m, z -0.06 m) are the URDF's Head_upper / Head_lower collision shapes.
    IMU site at the URDF's imu_joint origin.
  - legs: hip joints at (+-0.1934, +-0.0465, 0) m, hip mass 0.678 kg; hip-to-thigh
    offset 0.0955 m (the URDF's thigh joint origin); thigh 0.213 m, 1.152 kg; calf
    0.213 m, 0.154 kg; foot sphere r 0.022 m, 0.04 kg (the URDF's foot link). Link
    centres of mass and inertia diagonals are the URDF's. Total mass
    6.921 + 4 x (0.678 + 1.152 + 0.154 + 0.04) = 15.017 kg.
  - joint ranges (the URDF's limits, rad): hip +-1.0472; front thigh -1.5708 .. 3.4907,
    rear thigh -0.5236 .. 4.5379; calf -2.7227 .. -0.83776.
  - torque limits: hip and thigh 23.7 N m (the URDF's effort); calf 45.43 N m, the
    Go2 knee's published peak torque (the URDF's 35.55 N m is the Go1 knee's; MuJoCo
    Menagerie's unitree_go2 uses 45.43 N m).
  - velocity limits (recorded, not simulated: nothing in this project bounds joint
    speed): hip and thigh 30.1 rad/s (the URDF's); calf 15.7 rad/s, the hip motor's
    30.1 rad/s divided by the knee's 45.43 / 23.7 torque ratio (the URDF's 20.07 rad/s
    goes with its 35.55 N m).

  Collision as in robots/go1/go1.xml: box trunk (and head), capsule thighs and
  shanks (the shank capsule stops short of the foot, so a foot on the ground is not a
  shank contact), sphere feet. Hips are visual only (contype/conaffinity 0). Nothing
  collides with itself: robot geoms have conaffinity 0, so they only touch the
  terrain (contype 1, conaffinity 1). Joint armature and friction loss are go1.xml's.
  Actuator gains (kp, kv) are set from conf/robot/go2.yaml when the scene is built.
-->
<mujoco model="go2">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.01" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="35" kv="0.5" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-1.0472 1.0472"/>
      <position forcerange="-23.7 23.7"/>
    </default>
    <default class="front_thigh">
      <joint axis="0 1 0" range="-1.5708 3.4907"/>
      <position forcerange="-23.7 23.7"/>
    </default>
    <default class="rear_thigh">
      <joint axis="0 1 0" range="-0.5236 4.5379"/>
      <position forcerange="-23.7 23.7"/>
    </default>
    <default class="calf">
      <joint axis="0 1 0" range="-2.7227 -0.83776"/>
      <position forcerange="-45.43 45.43"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="trunk" pos="0 0 0.36">
      <freejoint name="root"/>
      <inertial pos="0.021112 0 -0.005366" mass="6.921" diaginertia="0.02448 0.098077 0.107"/>
      <geom name="trunk" class="collide" type="box" size="0.1881 0.04675 0.057" rgba="0.8 0.8 0.82 1"/>
      <geom name="head_upper" class="collide" type="cylinder" size="0.05 0.045" pos="0.285 0 0.01" rgba="0.8 0.8 0.82 1"/>
      <geom name="head_lower" class="collide" type="sphere" size="0.047" pos="0.293 0 -0.06" rgba="0.8 0.8 0.82 1"/>
      <site name="imu" pos="-0.02557 0 0.04232"/>

      <body name="FR_hip" pos="0.1934 -0.0465 0">
        <inertial pos="-0.0054 -0.00194 -0.000105" mass="0.678" diaginertia="0.00048 0.000884 0.000596"/>
        <joint name="FR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 -0.08 0" euler="1.5708 0 0"/>
        <body name="FR_thigh" pos="0 -0.0955 0">
          <inertial pos="-0.00374 0.0223 -0.0327" mass="1.152" diaginertia="0.00584 0.0058 0.00103"/>
          <joint name="FR_thigh_joint" class="front_thigh"/>
          <geom name="FR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.00548 0.000975 -0.115" mass="0.154" diaginertia="0.00108 0.0011 0.0000329"/>
            <joint name="FR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="FR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="FR_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.04" diaginertia="9.6e-6 9.6e-6 9.6e-6"/>
              <geom name="FR_foot" class="collide" type="sphere" size="0.022" rgba="0.1 0.1 0.1 1"/>
              <site name="FR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="FL_hip" pos="0.1934 0.0465 0">
        <inertial pos="-0.0054 0.00194 -0.000105" mass="0.678" diaginertia="0.00048 0.000884 0.000596"/>
        <joint name="FL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 0.08 0" euler="1.5708 0 0"/>
        <body name="FL_thigh" pos="0 0.0955 0">
          <inertial pos="-0.00374 -0.0223 -0.0327" mass="1.152" diaginertia="0.00584 0.0058 0.00103"/>
          <joint name="FL_thigh_joint" class="front_thigh"/>
          <geom name="FL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.00548 -0.000975 -0.115" mass="0.154" diaginertia="0.00108 0.0011 0.0000329"/>
            <joint name="FL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="FL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="FL_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.04" diaginertia="9.6e-6 9.6e-6 9.6e-6"/>
              <geom name="FL_foot" class="collide" type="sphere" size="0.022" rgba="0.1 0.1 0.1 1"/>
              <site name="FL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RR_hip" pos="-0.1934 -0.0465 0">
        <inertial pos="0.0054 -0.00194 -0.000105" mass="0.678" diaginertia="0.00048 0.000884 0.000596"/>
        <joint name="RR_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 -0.08 0" euler="1.5708 0 0"/>
        <body name="RR_thigh" pos="0 -0.0955 0">
          <inertial pos="-0.00374 0.0223 -0.0327" mass="1.152" diaginertia="0.00584 0.0058 0.00103"/>
          <joint name="RR_thigh_joint" class="rear_thigh"/>
          <geom name="RR_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.00548 0.000975 -0.115" mass="0.154" diaginertia="0.00108 0.0011 0.0000329"/>
            <joint name="RR_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="RR_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="RR_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.04" diaginertia="9.6e-6 9.6e-6 9.6e-6"/>
              <geom name="RR_foot" class="collide" type="sphere" size="0.022" rgba="0.1 0.1 0.1 1"/>
              <site name="RR_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RL_hip" pos="-0.1934 0.0465 0">
        <inertial pos="0.0054 0.00194 -0.000105" mass="0.678" diaginertia="0.00048 0.000884 0.000596"/>
        <joint name="RL_hip_joint" class="hip"/>
        <geom type="cylinder" size="0.046 0.02" pos="0 0.08 0" euler="1.5708 0 0"/>
        <body name="RL_thigh" pos="0 0.0955 0">
          <inertial pos="-0.00374 -0.0223 -0.0327" mass="1.152" diaginertia="0.00584 0.0058 0.00103"/>
          <joint name="RL_thigh_joint" class="rear_thigh"/>
          <geom name="RL_thigh" class="collide" type="capsule" fromto="0 0 0 0 0 -0.19" size="0.02"/>
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.00548 -0.000975 -0.115" mass="0.154" diaginertia="0.00108 0.0011 0.0000329"/>
            <joint name="RL_calf_joint" class="calf"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.19" size="0.013"/>
            <geom name="RL_calf" class="collide" type="capsule" fromto="0 0 0 0 0 -0.16" size="0.013"/>
            <body name="RL_foot" pos="0 0 -0.213">
              <inertial pos="0 0 0" mass="0.04" diaginertia="9.6e-6 9.6e-6 9.6e-6"/>
              <geom name="RL_foot" class="collide" type="sphere" size="0.022" rgba="0.1 0.1 0.1 1"/>
              <site name="RL_foot" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="FR_hip" joint="FR_hip_joint" class="hip"/>
    <position name="FR_thigh" joint="FR_thigh_joint" class="front_thigh"/>
    <position name="FR_calf" joint="FR_calf_joint" class="calf"/>
    <position name="FL_hip" joint="FL_hip_joint" class="hip"/>
    <position name="FL_thigh" joint="FL_thigh_joint" class="front_thigh"/>
    <position name="FL_calf" joint="FL_calf_joint" class="calf"/>
    <position name="RR_hip" joint="RR_hip_joint" class="hip"/>
    <position name="RR_thigh" joint="RR_thigh_joint" class="rear_thigh"/>
    <position name="RR_calf" joint="RR_calf_joint" class="calf"/>
    <position name="RL_hip" joint="RL_hip_joint" class="hip"/>
    <position name="RL_thigh" joint="RL_thigh_joint" class="rear_thigh"/>
    <position name="RL_calf" joint="RL_calf_joint" class="calf"/>
  </actuator>
</mujoco>
