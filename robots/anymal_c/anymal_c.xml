<!--
  An ANYmal-C-class quadruped (seed 004's robot), written for this project from ANYbotics' public
  ANYmal C data: about 50 kg; base 0.6 x 0.3 x 0.2 m (collision box 0.53 x 0.27 x 0.18 m); HAA joints at
  (+-0.2999, +-0.104) m, HAA to HFE 0.1 m; thigh 0.285 m, shank 0.35 m (to the foot centre); 80 N m on every
  joint. Knees in the X configuration: front knees bend backwards, hind knees forwards (legged_gym's
  anymal_c pose: HFE +-0.4, KFE -+0.8). Joint names follow ANYbotics: <leg>_HAA/HFE/KFE with LF, RF, LH, RH.
  Collision: box trunk, capsule thighs and shanks (the shank capsule stops short of the foot), sphere feet;
  hips visual only. Robot geoms have conaffinity 0: they touch the terrain only, never each other.
  Actuator gains (kp, kv) are set from conf/robot/anymal_c.yaml when the scene is built.
  Generated once from the numbers above, then kept as plain MJCF.
-->
<mujoco model="anymal_c">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <joint armature="0.05" damping="0.0" frictionloss="0.1"/>
    <geom contype="0" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" rgba="0.25 0.25 0.28 1"/>
    <position kp="80" kv="2" inheritrange="0"/>
    <default class="hip">
      <joint axis="1 0 0" range="-0.72 0.72"/>
      <position forcerange="-80 80"/>
    </default>
    <default class="thigh">
      <joint axis="0 1 0" range="-9.42 9.42"/>
      <position forcerange="-80 80"/>
    </default>
    <default class="knee_front">
      <joint axis="0 1 0" range="-9.42 9.42"/>
      <position forcerange="-80 80"/>
    </default>
    <default class="knee_hind">
      <joint axis="0 1 0" range="-9.42 9.42"/>
      <position forcerange="-80 80"/>
    </default>
    <default class="collide">
      <geom contype="1" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0.62">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="28" diaginertia="0.2457 0.731033 0.825533"/>
      <geom name="base" class="collide" type="box" size="0.265 0.135 0.09" rgba="0.8 0.5 0.1 1"/>
      <site name="imu" pos="0 0 0"/>

      <body name="LF_HIP" pos="0.2999 0.104 0">
        <inertial pos="0 0.05 0" mass="2.04" diaginertia="0.001632 0.001904 0.001904"/>
        <joint name="LF_HAA" class="hip"/>
        <geom type="cylinder" size="0.06 0.02" euler="1.5708 0 0"/>
        <body name="LF_THIGH" pos="0 0.1 0">
          <inertial pos="0 0 -0.1425" mass="2.78" diaginertia="0.0199291 0.0199291 0.002224"/>
          <joint name="LF_HFE" class="thigh"/>
          <geom name="LF_THIGH" class="collide" type="capsule" fromto="0 0 0 0 0 -0.2565" size="0.04"/>
          <body name="LF_SHANK" pos="0 0 -0.285">
            <inertial pos="0 0 -0.175" mass="0.58" diaginertia="0.00601146 0.00601146 0.00018125"/>
            <joint name="LF_KFE" class="knee_front"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.32" size="0.025"/>
            <geom name="LF_SHANK" class="collide" type="capsule" fromto="0 0 0 0 0 -0.284" size="0.025"/>
            <body name="LF_FOOT" pos="0 0 -0.35">
              <inertial pos="0 0 0" mass="0.1" diaginertia="3.6e-05 3.6e-05 3.6e-05"/>
              <geom name="LF_FOOT" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="LF_FOOT" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RF_HIP" pos="0.2999 -0.104 0">
        <inertial pos="0 -0.05 0" mass="2.04" diaginertia="0.001632 0.001904 0.001904"/>
        <joint name="RF_HAA" class="hip"/>
        <geom type="cylinder" size="0.06 0.02" euler="1.5708 0 0"/>
        <body name="RF_THIGH" pos="0 -0.1 0">
          <inertial pos="0 0 -0.1425" mass="2.78" diaginertia="0.0199291 0.0199291 0.002224"/>
          <joint name="RF_HFE" class="thigh"/>
          <geom name="RF_THIGH" class="collide" type="capsule" fromto="0 0 0 0 0 -0.2565" size="0.04"/>
          <body name="RF_SHANK" pos="0 0 -0.285">
            <inertial pos="0 0 -0.175" mass="0.58" diaginertia="0.00601146 0.00601146 0.00018125"/>
            <joint name="RF_KFE" class="knee_front"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.32" size="0.025"/>
            <geom name="RF_SHANK" class="collide" type="capsule" fromto="0 0 0 0 0 -0.284" size="0.025"/>
            <body name="RF_FOOT" pos="0 0 -0.35">
              <inertial pos="0 0 0" mass="0.1" diaginertia="3.6e-05 3.6e-05 3.6e-05"/>
              <geom name="RF_FOOT" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="RF_FOOT" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="LH_HIP" pos="-0.2999 0.104 0">
        <inertial pos="0 0.05 0" mass="2.04" diaginertia="0.001632 0.001904 0.001904"/>
        <joint name="LH_HAA" class="hip"/>
        <geom type="cylinder" size="0.06 0.02" euler="1.5708 0 0"/>
        <body name="LH_THIGH" pos="0 0.1 0">
          <inertial pos="0 0 -0.1425" mass="2.78" diaginertia="0.0199291 0.0199291 0.002224"/>
          <joint name="LH_HFE" class="thigh"/>
          <geom name="LH_THIGH" class="collide" type="capsule" fromto="0 0 0 0 0 -0.2565" size="0.04"/>
          <body name="LH_SHANK" pos="0 0 -0.285">
            <inertial pos="0 0 -0.175" mass="0.58" diaginertia="0.00601146 0.00601146 0.00018125"/>
            <joint name="LH_KFE" class="knee_hind"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.32" size="0.025"/>
            <geom name="LH_SHANK" class="collide" type="capsule" fromto="0 0 0 0 0 -0.284" size="0.025"/>
            <body name="LH_FOOT" pos="0 0 -0.35">
              <inertial pos="0 0 0" mass="0.1" diaginertia="3.6e-05 3.6e-05 3.6e-05"/>
              <geom name="LH_FOOT" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="LH_FOOT" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

      <body name="RH_HIP" pos="-0.2999 -0.104 0">
        <inertial pos="0 -0.05 0" mass="2.04" diaginertia="0.001632 0.001904 0.001904"/>
        <joint name="RH_HAA" class="hip"/>
        <geom type="cylinder" size="0.06 0.02" euler="1.5708 0 0"/>
        <body name="RH_THIGH" pos="0 -0.1 0">
          <inertial pos="0 0 -0.1425" mass="2.78" diaginertia="0.0199291 0.0199291 0.002224"/>
          <joint name="RH_HFE" class="thigh"/>
          <geom name="RH_THIGH" class="collide" type="capsule" fromto="0 0 0 0 0 -0.2565" size="0.04"/>
          <body name="RH_SHANK" pos="0 0 -0.285">
            <inertial pos="0 0 -0.175" mass="0.58" diaginertia="0.00601146 0.00601146 0.00018125"/>
            <joint name="RH_KFE" class="knee_hind"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.32" size="0.025"/>
            <geom name="RH_SHANK" class="collide" type="capsule" fromto="0 0 0 0 0 -0.284" size="0.025"/>
            <body name="RH_FOOT" pos="0 0 -0.35">
              <inertial pos="0 0 0" mass="0.1" diaginertia="3.6e-05 3.6e-05 3.6e-05"/>
              <geom name="RH_FOOT" class="collide" type="sphere" size="0.03" rgba="0.1 0.1 0.1 1"/>
              <site name="RH_FOOT" pos="0 0 0"/>
            </body>
          </body>
        </body>
      </body>

    </body>
  </worldbody>

  <actuator>
    <position name="LF_HIP" joint="LF_HAA" class="hip"/>
    <position name="LF_THIGH" joint="LF_HFE" class="thigh"/>
    <position name="LF_SHANK" joint="LF_KFE" class="knee_front"/>
    <position name="RF_HIP" joint="RF_HAA" class="hip"/>
    <position name="RF_THIGH" joint="RF_HFE" class="thigh"/>
    <position name="RF_SHANK" joint="RF_KFE" class="knee_front"/>
    <position name="LH_HIP" joint="LH_HAA" class="hip"/>
    <position name="LH_THIGH" joint="LH_HFE" class="thigh"/>
    <position name="LH_SHANK" joint="LH_KFE" class="knee_hind"/>
    <position name="RH_HIP" joint="RH_HAA" class="hip"/>
    <position name="RH_THIGH" joint="RH_HFE" class="thigh"/>
    <position name="RH_SHANK" joint="RH_KFE" class="knee_hind"/>
  </actuator>
</mujoco>
