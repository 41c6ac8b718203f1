<!-- A small 8-joint quadruped (hip pitch and knee per leg), written for pybolero's tests to show
     that the locomotion environment works for robots other than EASY4: other body, joint, actuator
     and foot names, MuJoCo position actuators instead of DC motors. Requires MuJoCo 4.0.1 or newer.
     Units: m, kg, s, rad. Faces +x, left is +y. Torso `base` (free joint `base_free`, 1.5 kg), legs
     FL, FR, HL, HR with {leg}_hip and {leg}_knee (axis +y, range +-2 rad), toes {leg}_toe (spheres,
     r 0.02 m), position actuators (kp 15, 3 Nm). No sensors of its own: the environment adds the
     ones it needs. A test robot, kept with the tests' data (not shipped). -->
<mujoco model="quad8">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast">
    <flag warmstart="disable"/>
  </option>

  <default>
    <default class="quad8">
      <joint type="hinge" axis="0 1 0" range="-2 2" armature="0.005" damping="0.05"/>
      <position kp="15" kv="0.3" forcerange="-3 3" ctrlrange="-2 2"/>
      <default class="visual">
        <geom group="2" contype="0" conaffinity="0" density="0" rgba="0.3 0.6 0.3 1"/>
      </default>
      <default class="collision">
        <geom group="3" friction="0.8 0.005 0.0001"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0.23" childclass="quad8">
      <freejoint name="base_free"/>
      <inertial pos="0 0 0" mass="1.5" diaginertia="0.006 0.012 0.016"/>
      <geom name="base_box" class="collision" type="box" size="0.15 0.08 0.025"/>
      <geom class="visual" type="box" size="0.15 0.08 0.025"/>
      <body name="FL_thigh" pos="0.13 0.1 0">
        <inertial pos="0 0 -0.05" mass="0.12" diaginertia="1.2e-4 1.2e-4 1e-5"/>
        <joint name="FL_hip"/>
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <body name="FL_shank" pos="0 0 -0.1">
          <inertial pos="0 0 -0.05" mass="0.08" diaginertia="8e-5 8e-5 5e-6"/>
          <joint name="FL_knee"/>
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.085" size="0.01"/>
          <geom name="FL_toe" class="collision" type="sphere" pos="0 0 -0.1" size="0.02"/>
        </body>
      </body>
      <body name="FR_thigh" pos="0.13 -0.1 0">
        <inertial pos="0 0 -0.05" mass="0.12" diaginertia="1.2e-4 1.2e-4 1e-5"/>
        <joint name="FR_hip"/>
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <body name="FR_shank" pos="0 0 -0.1">
          <inertial pos="0 0 -0.05" mass="0.08" diaginertia="8e-5 8e-5 5e-6"/>
          <joint name="FR_knee"/>
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.085" size="0.01"/>
          <geom name="FR_toe" class="collision" type="sphere" pos="0 0 -0.1" size="0.02"/>
        </body>
      </body>
      <body name="HL_thigh" pos="-0.13 0.1 0">
        <inertial pos="0 0 -0.05" mass="0.12" diaginertia="1.2e-4 1.2e-4 1e-5"/>
        <joint name="HL_hip"/>
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <body name="HL_shank" pos="0 0 -0.1">
          <inertial pos="0 0 -0.05" mass="0.08" diaginertia="8e-5 8e-5 5e-6"/>
          <joint name="HL_knee"/>
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.085" size="0.01"/>
          <geom name="HL_toe" class="collision" type="sphere" pos="0 0 -0.1" size="0.02"/>
        </body>
      </body>
      <body name="HR_thigh" pos="-0.13 -0.1 0">
        <inertial pos="0 0 -0.05" mass="0.12" diaginertia="1.2e-4 1.2e-4 1e-5"/>
        <joint name="HR_hip"/>
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <geom class="visual" type="capsule" fromto="0 0 0 0 0 -0.1" size="0.012"/>
        <body name="HR_shank" pos="0 0 -0.1">
          <inertial pos="0 0 -0.05" mass="0.08" diaginertia="8e-5 8e-5 5e-6"/>
          <joint name="HR_knee"/>
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 -0.085" size="0.01"/>
          <geom name="HR_toe" class="collision" type="sphere" pos="0 0 -0.1" size="0.02"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="FL_hip" class="quad8" joint="FL_hip"/>
    <position name="FL_knee" class="quad8" joint="FL_knee"/>
    <position name="FR_hip" class="quad8" joint="FR_hip"/>
    <position name="FR_knee" class="quad8" joint="FR_knee"/>
    <position name="HL_hip" class="quad8" joint="HL_hip"/>
    <position name="HL_knee" class="quad8" joint="HL_knee"/>
    <position name="HR_hip" class="quad8" joint="HR_hip"/>
    <position name="HR_knee" class="quad8" joint="HR_knee"/>
  </actuator>

  <keyframe>
    <!-- legs straight: the toes (radius 0.02, 0.2 m below the hips) touch the ground -->
    <key name="home" qpos="0 0 0.22 1 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
