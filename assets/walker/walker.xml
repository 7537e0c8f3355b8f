<mujoco model="walker">
  <!--
    Walker-class full-body humanoid (Tian & Zhao, Sec. IV.B): about 46 kg, 1.35 m tall, leg 0.7 m
    (hip-pitch axis to ankle axis), foot 0.2275 m x 0.17 m. Figures and choices: README.md here.

    Conventions
      * Frames: x forward, y left, z up. All joint angles in radians.
      * Every body has an explicit <inertial>; inertiafromgeom="false" so MuJoCo and Pinocchio read
        the same numbers (geoms carry no mass).
      * Robot geoms collide with the floor only (contype=1, conaffinity=0): self-collision is off.
      * No floor here: walker_sim/sim/scene.py adds the ground, so Pinocchio can read this file as is.
      * Leg joint signs: hip pitch negative = flexion (thigh forward), knee positive = flexion,
        ankle pitch negative = toes up; hip/ankle roll positive = about +x.
  -->
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <option timestep="0.001" integrator="implicitfast"/>

  <default>
    <default class="walker">
      <geom contype="1" conaffinity="0" condim="3" friction="1.0 0.02 0.001" rgba="0.75 0.75 0.78 1"/>
      <site group="3" rgba="1 0.2 0.2 1" size="0.01"/>
      <default class="hip_yaw">
        <joint axis="0 0 1" armature="0.05" damping="1.0" actuatorfrcrange="-120 120"/>
        <position kp="3000" kv="100" forcerange="-120 120" inheritrange="1"/>
      </default>
      <default class="hip_roll">
        <joint axis="1 0 0" armature="0.1" damping="1.0" actuatorfrcrange="-200 200"/>
        <position kp="3000" kv="100" forcerange="-200 200" inheritrange="1"/>
      </default>
      <default class="hip_pitch">
        <joint axis="0 1 0" armature="0.1" damping="1.0" actuatorfrcrange="-250 250"/>
        <position kp="3000" kv="100" forcerange="-250 250" inheritrange="1"/>
      </default>
      <default class="knee">
        <joint axis="0 1 0" armature="0.1" damping="1.0" actuatorfrcrange="-300 300"/>
        <position kp="4000" kv="150" forcerange="-300 300" inheritrange="1"/>
      </default>
      <default class="ankle_pitch">
        <joint axis="0 1 0" armature="0.05" damping="0.5" actuatorfrcrange="-150 150"/>
        <position kp="2000" kv="60" forcerange="-150 150" inheritrange="1"/>
      </default>
      <default class="ankle_roll">
        <joint axis="1 0 0" armature="0.05" damping="0.5" actuatorfrcrange="-100 100"/>
        <position kp="2000" kv="60" forcerange="-100 100" inheritrange="1"/>
      </default>
      <default class="shoulder_pitch">
        <joint axis="0 1 0" armature="0.02" damping="0.5" actuatorfrcrange="-60 60"/>
        <position kp="500" kv="20" forcerange="-60 60" inheritrange="1"/>
      </default>
      <default class="shoulder_roll">
        <joint axis="1 0 0" armature="0.02" damping="0.5" actuatorfrcrange="-60 60"/>
        <position kp="500" kv="20" forcerange="-60 60" inheritrange="1"/>
      </default>
      <default class="elbow">
        <joint axis="0 1 0" armature="0.01" damping="0.5" actuatorfrcrange="-40 40"/>
        <position kp="300" kv="10" forcerange="-40 40" inheritrange="1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="pelvis" pos="0 0 0.86" childclass="walker">
      <freejoint name="root"/>
      <inertial pos="0 0 -0.02" mass="7.5" diaginertia="0.0685 0.0325 0.0765"/>
      <geom name="pelvis" type="box" size="0.09 0.15 0.07" pos="0 0 0"/>
      <site name="imu" pos="0 0 0"/>

      <!-- left leg: hip yaw, roll and pitch axes intersect at the hip centre -->
      <body name="left_hip_yaw_link" pos="0 0.1025 -0.06">
        <inertial pos="0 0 0.04" mass="1.3" diaginertia="0.0021667 0.0021667 0.0021667"/>
        <joint name="left_hip_yaw" class="hip_yaw" range="-0.6 0.6"/>
        <body name="left_hip_roll_link">
          <inertial pos="-0.02 0 0" mass="2.2" diaginertia="0.0036667 0.0054267 0.0054267"/>
          <joint name="left_hip_roll" class="hip_roll" range="-0.35 0.6"/>
          <geom name="left_hip" type="sphere" size="0.06"/>
          <body name="left_thigh">
            <inertial pos="0 0 -0.18" mass="5.4" diaginertia="0.059985 0.059985 0.00972"/>
            <joint name="left_hip_pitch" class="hip_pitch" range="-1.8 0.6"/>
            <geom name="left_thigh" type="capsule" size="0.055" fromto="0 0 -0.04 0 0 -0.31"/>
            <body name="left_shank" pos="0 0 -0.35">
              <inertial pos="0 0 -0.13" mass="3.3" diaginertia="0.03575 0.03575 0.004125"/>
              <joint name="left_knee" class="knee" range="0 2.2"/>
              <geom name="left_shank" type="capsule" size="0.045" fromto="0 0 -0.02 0 0 -0.30"/>
              <body name="left_ankle_pitch_link" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.5" diaginertia="0.0003 0.0003 0.0003"/>
                <joint name="left_ankle_pitch" class="ankle_pitch" range="-0.9 0.7"/>
                <body name="left_foot">
                  <inertial pos="0 0 -0.07" mass="1.5" diaginertia="0.003925 0.006782 0.010082"/>
                  <joint name="left_ankle_roll" class="ankle_roll" range="-0.4 0.4"/>
                  <geom name="left_ankle" type="sphere" size="0.035" contype="0"/>
                  <geom name="left_foot" type="box" size="0.11375 0.085 0.015" pos="0 0 -0.085"
                        rgba="0.3 0.3 0.35 1"/>
                  <site name="left_foot_ft" pos="0 0 0"/>
                  <site name="left_sole" pos="0 0 -0.1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg: the mirror image of the left one -->
      <body name="right_hip_yaw_link" pos="0 -0.1025 -0.06">
        <inertial pos="0 0 0.04" mass="1.3" diaginertia="0.0021667 0.0021667 0.0021667"/>
        <joint name="right_hip_yaw" class="hip_yaw" range="-0.6 0.6"/>
        <body name="right_hip_roll_link">
          <inertial pos="-0.02 0 0" mass="2.2" diaginertia="0.0036667 0.0054267 0.0054267"/>
          <joint name="right_hip_roll" class="hip_roll" range="-0.6 0.35"/>
          <geom name="right_hip" type="sphere" size="0.06"/>
          <body name="right_thigh">
            <inertial pos="0 0 -0.18" mass="5.4" diaginertia="0.059985 0.059985 0.00972"/>
            <joint name="right_hip_pitch" class="hip_pitch" range="-1.8 0.6"/>
            <geom name="right_thigh" type="capsule" size="0.055" fromto="0 0 -0.04 0 0 -0.31"/>
            <body name="right_shank" pos="0 0 -0.35">
              <inertial pos="0 0 -0.13" mass="3.3" diaginertia="0.03575 0.03575 0.004125"/>
              <joint name="right_knee" class="knee" range="0 2.2"/>
              <geom name="right_shank" type="capsule" size="0.045" fromto="0 0 -0.02 0 0 -0.30"/>
              <body name="right_ankle_pitch_link" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.5" diaginertia="0.0003 0.0003 0.0003"/>
                <joint name="right_ankle_pitch" class="ankle_pitch" range="-0.9 0.7"/>
                <body name="right_foot">
                  <inertial pos="0 0 -0.07" mass="1.5" diaginertia="0.003925 0.006782 0.010082"/>
                  <joint name="right_ankle_roll" class="ankle_roll" range="-0.4 0.4"/>
                  <geom name="right_ankle" type="sphere" size="0.035" contype="0"/>
                  <geom name="right_foot" type="box" size="0.11375 0.085 0.015" pos="0 0 -0.085"
                        rgba="0.3 0.3 0.35 1"/>
                  <site name="right_foot_ft" pos="0 0 0"/>
                  <site name="right_sole" pos="0 0 -0.1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- upper body: the torso is rigidly attached to the pelvis (no waist joint) -->
      <body name="torso" pos="0 0 0.1">
        <inertial pos="-0.01 0 0.12" mass="5.5" diaginertia="0.072233 0.045833 0.0561"/>
        <geom name="torso" type="box" size="0.09 0.15 0.13" pos="0 0 0.13"/>
        <body name="head" pos="0 0 0.26">
          <inertial pos="0.01 0 0.035" mass="1.0" diaginertia="0.00361 0.00361 0.00361"/>
          <geom name="head" type="sphere" size="0.095" pos="0 0 0.035"/>
        </body>

        <body name="left_shoulder_pitch_link" pos="0 0.19 0.2">
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00031187 0.00030375 0.00031187"/>
          <joint name="left_shoulder_pitch" class="shoulder_pitch" range="-3.0 1.5"/>
          <body name="left_upper_arm">
            <inertial pos="0 0 -0.11" mass="0.85" diaginertia="0.0047671 0.0047671 0.00068"/>
            <joint name="left_shoulder_roll" class="shoulder_roll" range="-0.3 2.5"/>
            <geom name="left_upper_arm" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.25"/>
            <body name="left_forearm" pos="0 0 -0.25">
              <inertial pos="0 0 -0.11" mass="0.65" diaginertia="0.0030645 0.0030645 0.00039813"/>
              <joint name="left_elbow" class="elbow" range="-2.3 0"/>
              <geom name="left_forearm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.23"/>
            </body>
          </body>
        </body>

        <body name="right_shoulder_pitch_link" pos="0 -0.19 0.2">
          <inertial pos="0 0 0" mass="0.3" diaginertia="0.00031187 0.00030375 0.00031187"/>
          <joint name="right_shoulder_pitch" class="shoulder_pitch" range="-3.0 1.5"/>
          <body name="right_upper_arm">
            <inertial pos="0 0 -0.11" mass="0.85" diaginertia="0.0047671 0.0047671 0.00068"/>
            <joint name="right_shoulder_roll" class="shoulder_roll" range="-2.5 0.3"/>
            <geom name="right_upper_arm" type="capsule" size="0.04" fromto="0 0 0 0 0 -0.25"/>
            <body name="right_forearm" pos="0 0 -0.25">
              <inertial pos="0 0 -0.11" mass="0.65" diaginertia="0.0030645 0.0030645 0.00039813"/>
              <joint name="right_elbow" class="elbow" range="-2.3 0"/>
              <geom name="right_forearm" type="capsule" size="0.035" fromto="0 0 0 0 0 -0.23"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="left_hip_yaw" joint="left_hip_yaw" class="hip_yaw"/>
    <position name="left_hip_roll" joint="left_hip_roll" class="hip_roll"/>
    <position name="left_hip_pitch" joint="left_hip_pitch" class="hip_pitch"/>
    <position name="left_knee" joint="left_knee" class="knee"/>
    <position name="left_ankle_pitch" joint="left_ankle_pitch" class="ankle_pitch"/>
    <position name="left_ankle_roll" joint="left_ankle_roll" class="ankle_roll"/>
    <position name="right_hip_yaw" joint="right_hip_yaw" class="hip_yaw"/>
    <position name="right_hip_roll" joint="right_hip_roll" class="hip_roll"/>
    <position name="right_hip_pitch" joint="right_hip_pitch" class="hip_pitch"/>
    <position name="right_knee" joint="right_knee" class="knee"/>
    <position name="right_ankle_pitch" joint="right_ankle_pitch" class="ankle_pitch"/>
    <position name="right_ankle_roll" joint="right_ankle_roll" class="ankle_roll"/>
    <position name="left_shoulder_pitch" joint="left_shoulder_pitch" class="shoulder_pitch"/>
    <position name="left_shoulder_roll" joint="left_shoulder_roll" class="shoulder_roll"/>
    <position name="left_elbow" joint="left_elbow" class="elbow"/>
    <position name="right_shoulder_pitch" joint="right_shoulder_pitch" class="shoulder_pitch"/>
    <position name="right_shoulder_roll" joint="right_shoulder_roll" class="shoulder_roll"/>
    <position name="right_elbow" joint="right_elbow" class="elbow"/>
  </actuator>

  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_acc" site="imu"/>
    <force name="left_foot_force" site="left_foot_ft"/>
    <torque name="left_foot_torque" site="left_foot_ft"/>
    <force name="right_foot_force" site="right_foot_ft"/>
    <torque name="right_foot_torque" site="right_foot_ft"/>
    <jointpos name="left_hip_yaw_pos" joint="left_hip_yaw"/>
    <jointpos name="left_hip_roll_pos" joint="left_hip_roll"/>
    <jointpos name="left_hip_pitch_pos" joint="left_hip_pitch"/>
    <jointpos name="left_knee_pos" joint="left_knee"/>
    <jointpos name="left_ankle_pitch_pos" joint="left_ankle_pitch"/>
    <jointpos name="left_ankle_roll_pos" joint="left_ankle_roll"/>
    <jointpos name="right_hip_yaw_pos" joint="right_hip_yaw"/>
    <jointpos name="right_hip_roll_pos" joint="right_hip_roll"/>
    <jointpos name="right_hip_pitch_pos" joint="right_hip_pitch"/>
    <jointpos name="right_knee_pos" joint="right_knee"/>
    <jointpos name="right_ankle_pitch_pos" joint="right_ankle_pitch"/>
    <jointpos name="right_ankle_roll_pos" joint="right_ankle_roll"/>
    <jointpos name="left_shoulder_pitch_pos" joint="left_shoulder_pitch"/>
    <jointpos name="left_shoulder_roll_pos" joint="left_shoulder_roll"/>
    <jointpos name="left_elbow_pos" joint="left_elbow"/>
    <jointpos name="right_shoulder_pitch_pos" joint="right_shoulder_pitch"/>
    <jointpos name="right_shoulder_roll_pos" joint="right_shoulder_roll"/>
    <jointpos name="right_elbow_pos" joint="right_elbow"/>
    <jointvel name="left_hip_yaw_vel" joint="left_hip_yaw"/>
    <jointvel name="left_hip_roll_vel" joint="left_hip_roll"/>
    <jointvel name="left_hip_pitch_vel" joint="left_hip_pitch"/>
    <jointvel name="left_knee_vel" joint="left_knee"/>
    <jointvel name="left_ankle_pitch_vel" joint="left_ankle_pitch"/>
    <jointvel name="left_ankle_roll_vel" joint="left_ankle_roll"/>
    <jointvel name="right_hip_yaw_vel" joint="right_hip_yaw"/>
    <jointvel name="right_hip_roll_vel" joint="right_hip_roll"/>
    <jointvel name="right_hip_pitch_vel" joint="right_hip_pitch"/>
    <jointvel name="right_knee_vel" joint="right_knee"/>
    <jointvel name="right_ankle_pitch_vel" joint="right_ankle_pitch"/>
    <jointvel name="right_ankle_roll_vel" joint="right_ankle_roll"/>
    <jointvel name="left_shoulder_pitch_vel" joint="left_shoulder_pitch"/>
    <jointvel name="left_shoulder_roll_vel" joint="left_shoulder_roll"/>
    <jointvel name="left_elbow_vel" joint="left_elbow"/>
    <jointvel name="right_shoulder_pitch_vel" joint="right_shoulder_pitch"/>
    <jointvel name="right_shoulder_roll_vel" joint="right_shoulder_roll"/>
    <jointvel name="right_elbow_vel" joint="right_elbow"/>
  </sensor>
  <!-- ctrl = the joint positions, so the position servos hold the pose. Solved for sole z = 0, feet
       flat at x = 0, y = +-0.1025, pelvis level and CoM x = 0 (over mid-feet); see README.md. -->
  <keyframe>
    <key name="stand"
         qpos="-0.0047184 0 0.8580162 1 0 0 0 0 0 -0.0817596 0.15 -0.0682404 0 0 0 -0.0817596 0.15 -0.0682404 0 0 0.15 -0.3 0 -0.15 -0.3"
         ctrl="0 0 -0.0817596 0.15 -0.0682404 0 0 0 -0.0817596 0.15 -0.0682404 0 0 0.15 -0.3 0 -0.15 -0.3"/>
    <key name="walk_ready"
         qpos="-0.0254859 0 0.83 1 0 0 0 0 0 -0.3294466 0.5828524 -0.2534059 0 0 0 -0.3294466 0.5828524 -0.2534059 0 0 0.15 -0.3 0 -0.15 -0.3"
         ctrl="0 0 -0.3294466 0.5828524 -0.2534059 0 0 0 -0.3294466 0.5828524 -0.2534059 0 0 0.15 -0.3 0 -0.15 -0.3"/>
  </keyframe>
</mujoco>
