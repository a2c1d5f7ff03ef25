<!--
  ReachStim virtual patient: a 3-DoF passive exoskeleton with the user's arm strapped in.

  Frames follow Klauer et al. 2014, equations (1)-(2): global (exoskeleton) frame at the shoulder
  centre, x forward, z up, y towards the body midline (right arm). The hand is
      p = -(l_u R(theta_u, phi_u) + l_f R(theta_u, phi_u) R(theta_f, phi_f)) e_z,
      R(theta, phi) = Rz(phi) Ry(-theta),
  so the outer joint turns about world z (phi_u, horizontal rotation, positive inward), the next
  about -y (theta_u, shoulder elevation: 0 = hanging, pi/2 = pointing forward), the forearm frame is
  turned by the fixed humeral rotation Rz(phi_f) and flexes about its own -y (theta_f, elbow).

  The numbers below are a nominal 75 kg / 1.78 m subject. VirtualPatient overwrites segment lengths,
  masses, centres of mass, inertias, phi_f and damping from the subject at run time, so this file
  fixes the structure only. Contacts are disabled (nothing collides); joint limits are the only
  MuJoCo constraints. Brakes, springs, muscles and passive tissue act through qfrc_applied.
-->
<mujoco model="reachstim_exo_arm">
  <!-- MuJoCo 2.2.2 defaults autolimits to false; say it explicitly (VIRTUAL_PATIENT.md 3.3). -->
  <compiler angle="radian" autolimits="true"/>
  <!-- 4 ms semi-implicit Euler with implicit joint damping: 10 steps per 40 ms control tick. -->
  <option timestep="0.004" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable" frictionloss="disable"/>
  </option>
  <!-- Only the three joint limits can be active. -->
  <size njmax="8" nconmax="1" nstack="2000"/>

  <default>
    <joint type="hinge" armature="0.005" damping="0.5" limited="true" solreflimit="0.02 1"/>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
  </default>

  <worldbody>
    <!-- The horizontal-rotation link of the exoskeleton (elevation lever carrier). -->
    <body name="horizontal_link" pos="0 0 0">
      <joint name="phi_u" axis="0 0 1" range="-1.134 1.658"/>
      <inertial pos="0 0 0" mass="0.3" diaginertia="0.002 0.002 0.002"/>
      <!-- Upper arm with the exoskeleton's upper-arm shell. -->
      <body name="upper_arm" pos="0 0 0">
        <joint name="theta_u" axis="0 -1 0" range="-0.175 2.182"/>
        <inertial pos="0 0 -0.146" mass="2.9" diaginertia="0.030 0.030 0.003"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.331" size="0.045"/>
        <!-- Forearm + hand with the forearm shell; quat = Rz(phi_f), nominal phi_f = 0.35 rad. -->
        <body name="forearm" pos="0 0 -0.331" quat="0.98473 0 0 0.17411">
          <joint name="theta_f" axis="0 -1 0" range="0 2.653"/>
          <inertial pos="0 0 -0.17" mass="2.15" diaginertia="0.027 0.027 0.002"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.31" size="0.035"/>
          <site name="hand_marker" pos="0 0 -0.31" size="0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
