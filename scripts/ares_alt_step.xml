<?xml version="1.0"?>
<!-- ARES 10 m altitude step at 167 m/s, h = 8046.72 m, under LQI (written by harness/ares/design.py). -->
<runscript name="ARES 10 m altitude step">
  <description>Design rate 100 Hz (the FCS samples every 2 frames = 0.02 s, ref-paper VI). Stock command:
    jsbsim --root . --script scripts/ares_alt_step.xml --simulation-rate 100
    (without --simulation-rate the command forces 120 Hz: the law then samples at 60 Hz and still flies).
    Harness: harness run scripts/ares_alt_step.xml (keeps the script's dt).
    Trimmed level flight (aircraft/ares/ic_167.xml, harness.trim), LQI engaged at 0.05 s,
    sensor noise OFF.</description>
  <use aircraft="ares" initialize="ic_167"/>
  <run start="0.0" end="100" dt="0.010000">
    <property value="1">simulation/randomseed</property>
    <property value="7920">systems/sensors/unit-noise/alt_m/randomseed</property>
    <property value="7921">systems/sensors/unit-noise/vt_mps/randomseed</property>
    <property value="7922">systems/sensors/unit-noise/alpha_rad/randomseed</property>
    <property value="7923">systems/sensors/unit-noise/beta_rad/randomseed</property>
    <property value="7924">systems/sensors/unit-noise/p_radps/randomseed</property>
    <property value="7925">systems/sensors/unit-noise/q_radps/randomseed</property>
    <property value="7926">systems/sensors/unit-noise/r_radps/randomseed</property>
    <property value="7927">systems/sensors/unit-noise/phi_rad/randomseed</property>
    <property value="7928">systems/sensors/unit-noise/theta_rad/randomseed</property>
    <property value="7929">systems/sensors/unit-noise/psi_rad/randomseed</property>
    <property value="7930">systems/sensors/unit-noise/ax_mps2/randomseed</property>
    <property value="7931">systems/sensors/unit-noise/ay_mps2/randomseed</property>
    <property value="7932">systems/sensors/unit-noise/az_mps2/randomseed</property>
    <property value="0">systems/sensors/noise-gain</property>
    <!-- pitch, roll and yaw rates by second-order Adams-Bashforth, as the body velocities (JSBSim's
         default rectangular Euler puts the rates half a frame behind the moments that drive them) -->
    <property value="3">simulation/integrator/rate/rotational</property>
    <property value="1">fcs/actuator-bypass</property>
    <property value="0.2065000047">fcs/elevator-cmd-norm</property>
    <property value="0.0897938279">fcs/throttle-cmd-norm</property>
    <property value="8046.720">systems/lqi/trim/alt-m</property>
    <property value="166.898268">systems/lqi/trim/u-mps</property>
    <property value="0.0349065832">systems/lqi/trim/alpha-rad</property>
    <property value="0.0349065832">systems/lqi/trim/theta-rad</property>
    <property value="0.0897938279">systems/lqi/trim/throttle-norm</property>
    <property value="0.0720820998">systems/lqi/trim/elevator-rad</property>
    <property value="0">systems/lqi/trim/psi-rad</property>
    <property value="0">systems/lqi/enabled</property>

    <event name="Engage LQI">
      <description>Release the actuators (bypassed while the model initialises, so that every actuator state starts at its trim command) and close the loops once the 50 Hz sensors hold their first samples.</description>
      <condition> simulation/sim-time-sec ge 0.05 </condition>
      <set name="fcs/actuator-bypass" value="0"/>
      <set name="systems/lqi/enabled" value="1"/>
    </event>
    <event name="Reference step">
      <description>Step the altitude reference by systems/lqi/alt-step-m (default 10 m) at 10 s.</description>
      <condition> simulation/sim-time-sec ge 10.0 </condition>
      <set name="systems/lqi/alt-step-on" value="1"/>
      <notify>
        <property caption="altitude m">position/h-sl-meters</property>
        <property caption="airspeed ft/s">velocities/vt-fps</property>
      </notify>
    </event>
  </run>
</runscript>
