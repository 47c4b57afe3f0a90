"""Write ``systems/eftv_sensors.xml``: the EFTV instrumentation at 40 Hz.

Run ``python -m harness.eftv.sensor_file``. Each sensor output (SI, in
``systems/sensors/<column>``) is ``scale * truth + bias + noise-gain * sigma * n``
with ``n`` a unit Gaussian drawn by a JSBSim <sensor> (seeded through its
``randomseed`` property), sampled every frame (120 Hz at dt = 1/120 s) for the
flight computer, whose laws run every frame too; the flight record takes every third
sample (40 Hz; the paper asks for at least 25 Hz), as telemetry decimates a faster
bus. ``sigma``, ``bias`` and ``scale`` are properties
(``systems/sensors/sigma/<column>`` ...), so a script or sweep can set them.
The noise levels are ESTIMATES typical of a MEMS/FOG inertial unit, a GPS
receiver and a flush air-data system; they are listed in :data:`SENSORS`.
"""

from pathlib import Path

from harness import generated
from harness.paths import PACKAGE_ROOT
from harness.units import FT_TO_M, PSF_TO_PA

# Frames per sensor sample. Every frame: with the sensors (and so the law's commands) stepping every 3
# frames, the 40 Hz record point-sampled the elevons at one fixed phase of their response to each
# command step, and equation error read that aliasing as an aileron effectiveness 1.5 % low (z -8 on
# every null record; benchmarks/ee_null_bias.py). Sampled every frame and recorded every third, the bias
# is gone (-0.0009, z -0.35, 3 records).
EXECRATE = 1

# When the FCS runs, JSBSim has already propagated the state of this frame (rates, attitudes, position,
# GPS velocity are current) but not yet recomputed the auxiliary values and the forces (alpha, beta, Mach,
# V, qbar, specific forces, and the elevons, whose actuators run after the sensors, still hold the previous
# frame's values; checked frame by frame). The current ones are delayed by one frame so that every channel
# of a sample describes the same instant, as one instrument sampling all channels at once would.
CURRENT_AT_FCS = {"p_radps", "q_radps", "r_radps", "phi_rad", "theta_rad", "psi_rad", "lat_deg", "lon_deg", "alt_m",
                  "v_north_mps", "v_east_mps", "v_down_mps"}

# column, truth property, scale to SI, sigma (SI), what the sigma represents
SENSORS = [
    # specific force at the CG: non-gravitational body force over mass (accelerations/a-pilot-* would be
    # one frame older than the air data: JSBSim computes it before this frame's forces)
    ("ax_mps2", ("forces/fbx-total-lbs", "inertia/mass-slugs"), FT_TO_M, 0.02, "accelerometer noise 0.02 m/s2"),
    ("ay_mps2", ("forces/fby-total-lbs", "inertia/mass-slugs"), FT_TO_M, 0.02, "accelerometer noise 0.02 m/s2"),
    ("az_mps2", ("forces/fbz-total-lbs", "inertia/mass-slugs"), FT_TO_M, 0.02, "accelerometer noise 0.02 m/s2"),
    ("p_radps", "velocities/p-rad_sec", 1.0, 0.001, "gyro noise 0.06 deg/s"),
    ("q_radps", "velocities/q-rad_sec", 1.0, 0.001, "gyro noise 0.06 deg/s"),
    ("r_radps", "velocities/r-rad_sec", 1.0, 0.001, "gyro noise 0.06 deg/s"),
    ("phi_rad", "attitude/phi-rad", 1.0, 0.002, "attitude 0.1 deg"),
    ("theta_rad", "attitude/theta-rad", 1.0, 0.002, "attitude 0.1 deg"),
    ("psi_rad", "attitude/psi-rad", 1.0, 0.003, "heading 0.17 deg"),
    ("lat_deg", "position/lat-geod-deg", 1.0, 2.7e-5, "GPS 3 m"),
    ("lon_deg", "position/long-gc-deg", 1.0, 2.7e-5, "GPS 3 m at the equator"),
    ("alt_m", "position/h-sl-meters", 1.0, 5.0, "GPS 5 m"),
    ("v_north_mps", "velocities/v-north-fps", FT_TO_M, 0.1, "GPS 0.1 m/s"),
    ("v_east_mps", "velocities/v-east-fps", FT_TO_M, 0.1, "GPS 0.1 m/s"),
    ("v_down_mps", "velocities/v-down-fps", FT_TO_M, 0.1, "GPS 0.1 m/s"),
    ("mach", "velocities/mach", 1.0, 0.002, "air data"),
    ("vt_mps", "velocities/vt-fps", FT_TO_M, 0.5, "air data 0.5 m/s"),
    ("alpha_rad", "aero/alpha-rad", 1.0, 0.002, "flush air data 0.1 deg"),
    ("beta_rad", "aero/beta-rad", 1.0, 0.002, "flush air data 0.1 deg"),
    ("qbar_pa", "aero/qbar-psf", PSF_TO_PA, 20.0, "air data 20 Pa"),
    ("elevator_rad", "fcs/elevator-pos-rad", 1.0, 0.0002, "position pick-off (RVDT) 0.01 deg"),
    ("aileron_rad", "fcs/aileron-pos-rad", 1.0, 0.0002, "position pick-off (RVDT) 0.01 deg"),
    ("left_elevon_rad", "fcs/left-elevon-pos-rad", 1.0, 0.0002, "position pick-off (RVDT) 0.01 deg"),
    ("right_elevon_rad", "fcs/right-elevon-pos-rad", 1.0, 0.0002, "position pick-off (RVDT) 0.01 deg"),
]


def _settings(column, truth, scale, sigma, note):
    return f"""
  <!-- {column}: truth {truth}; ESTIMATE sigma {sigma:g} ({note}) -->
  <property value="{sigma:g}">systems/sensors/sigma/{column}</property>
  <property value="0">systems/sensors/bias/{column}</property>
  <property value="1">systems/sensors/scale/{column}</property>"""


def _alignment(column, truth, scale, sigma, note):
    if column not in CURRENT_AT_FCS:
        return ""
    return f"""
    <fcs_function name="systems/sensors/aligned/{column}">
      <function><property>systems/sensors/latest/{column}</property></function>
    </fcs_function>
    <fcs_function name="systems/sensors/latest/{column}">
      <function><property>{truth}</property></function>
    </fcs_function>"""


def _truth(column, truth):
    """XML of the true value a sensor reads."""
    if column in CURRENT_AT_FCS:
        return f"<property>systems/sensors/aligned/{column}</property>"
    if isinstance(truth, tuple):
        return f"<quotient><property>{truth[0]}</property><property>{truth[1]}</property></quotient>"
    return f"<property>{truth}</property>"


def truth_text(truth):
    return " / ".join(truth) if isinstance(truth, tuple) else truth


def _sensor(column, truth, scale, sigma, note):
    truth = _truth(column, truth)
    return f"""
    <sensor name="systems/sensors/unit-noise/{column}">
      <input>systems/sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <fcs_function name="systems/sensors/{column}">
      <function>
        <sum>
          <product>
            {truth}
            <value>{scale:.12g}</value>
            <property>systems/sensors/scale/{column}</property>
          </product>
          <property>systems/sensors/bias/{column}</property>
          <product>
            <property>systems/sensors/noise-gain</property>
            <property>systems/sensors/sigma/{column}</property>
            <property>systems/sensors/unit-noise/{column}</property>
          </product>
        </sum>
      </function>
    </fcs_function>"""


def text():
    settings = "".join(_settings(*row) for row in SENSORS)
    body = "".join(_sensor(*row) for row in SENSORS)
    alignment = "".join(_alignment(*row) for row in SENSORS)
    return f"""<?xml version="1.0"?>
<!--
  EFTV instrumentation (generated by harness/eftv/sensor_file.py;
  hand edits to this file are welcome: the generator will not overwrite an edited file).

  Inputs   the true states (JSBSim properties named in each comment)
  Outputs  systems/sensors/<column>, SI, sampled every frame (120 Hz at dt = 1/120 s) for the
           flight computer; flight records take every third sample (40 Hz, GALEMBECK asks for at
           least 25 Hz): ax ay az (specific force at the nominal CG, body axes,
           about -9.8 m/s2 on z in level flight), p q r, phi theta psi, GPS position and velocity,
           Mach, V, alpha, beta, qbar, elevon positions.
  Settings systems/sensors/noise-gain (0 switches all noise off), and per column
           systems/sensors/sigma/<column>, bias/<column>, scale/<column>.
  Timing   all channels of a sample describe the state one frame (8.3 ms) before its time stamp.
  Seeding  each unit-noise sensor has its own .../randomseed property (harness.run.apply_seed sets them).
-->
<system name="eftv_sensors">
  <property value="0">systems/sensors/zero</property>
  <property value="1">systems/sensors/noise-gain</property>{settings}
  <!-- every frame: the previous frame's value of the channels that are current when the FCS runs
       (see harness/eftv/sensor_file.py), so that all channels of a sample describe the same instant -->
  <channel name="sensor-alignment">{alignment}
  </channel>
  <channel name="sensors"{f' execrate="{EXECRATE}"' if EXECRATE > 1 else ""}>{body}
  </channel>
</system>
"""


COMMAND = "python -m harness.eftv.sensor_file"


def write(path=None, force=False):
    """Write the sensor system file; refuses (InputError) to overwrite a hand-edited one unless ``force``."""
    path = Path(path) if path else PACKAGE_ROOT / "systems" / "eftv_sensors.xml"
    return generated.write(path, text(), COMMAND, force)


def _main():
    args = generated.generator_arguments(__doc__.splitlines()[0]).parse_args()
    root = Path(args.root) if args.root else PACKAGE_ROOT
    print(f"wrote {write(root / 'systems' / 'eftv_sensors.xml', args.force)}")


if __name__ == "__main__":
    raise SystemExit(generated.main(_main))
