"""Truth models that differ from the nominal one by a hidden effect drawn from a family.

Used by the tests and benchmarks of the diagnosis: :func:`draw` picks an effect
kind and its size at random (seeded), :func:`make_truth_root` copies a JSBSim
root to a scratch folder and edits the copy's XML (lxml, comments kept) so that
``harness fly --root COPY`` makes truth data. The diagnosis is never told what
was drawn; the drawn effect is returned so that the caller can check the answer.

The edits are written independently of the diagnosis' own model extensions
(:mod:`harness.diagnose.extend`), so that a test does not check the pipeline
against itself.
"""

import math
import shutil
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

DEG = math.pi / 180.0

# kind -> (size range(s), unit, what the size means); sizes are drawn uniformly from one of the ranges.
FAMILY = {
    "pitch_damping": ([(-2.0, -0.8)], "1/rad of q-hat", "increment of Cm per q-hat (q L_ref / 2V)"),
    "cm_alpha": ([(-0.025, -0.010), (0.010, 0.025)], "1/rad", "increment of Cm per rad of alpha"),
    "control_effectiveness": ([(0.6, 0.8), (1.25, 1.45)], "-", "factor on the control's own tables"),
    # elevator only: above 25 ms on the aileron the roll loop, and above 30 ms the elevator loop at Mach 2 go unstable; below 15 ms a delay
    # is lost in the 40 Hz sampling (the truth quantises the delay to whole 1/120 s frames)
    "control_delay": ([(0.015, 0.028)], "s", "pure delay between the measured elevator and its aerodynamic effect"),
    "cg_shift": ([(-0.06, -0.025), (0.025, 0.06)], "m", "CG displacement along x, aft positive"),
    "alpha_sensor_bias": ([(-0.8 * DEG, -0.3 * DEG), (0.3 * DEG, 0.8 * DEG)], "rad", "bias of the alpha sensor"),
}
# ARES (aircraft/ares): the same kinds sized on its own derivatives (Cmq -19.97 per q-hat, Cm_alpha -0.737/rad;
# harness/ares/constants.py): Cmq increments of 25-50 % (at 23 %, -4.5, neither the replay nor equation error
# was significant), Cm_alpha increments of 10-25 %. The truth's LQI must stay clear of the elevator's
# +10 deg limit (checked by flying the family's extremes): with 10 ms of extra elevator delay (one frame at
# the scripts' 100 Hz) the elevator already sits on its limit 4 % of the multistep record (70 % at 40 ms),
# and at 0.7 effectiveness 40 %, so delays are left out and losses of effectiveness kept to 8-15 %; an
# alpha-sensor bias above about 0.5 deg gives the law's engagement a transient beyond alpha 7 deg.
ARES_FAMILY = {
    "pitch_damping": ([(-10.0, -5.0)], "1/rad of q-hat", "increment of Cm per q-hat (q c / 2V)"),
    "cm_alpha": ([(-0.18, -0.08), (0.08, 0.18)], "1/rad", "increment of Cm per rad of alpha"),
    "control_effectiveness": ([(0.85, 0.92), (1.2, 1.45)], "-", "factor on the control's own tables"),
    "cg_shift": FAMILY["cg_shift"],
    "alpha_sensor_bias": ([(-0.45 * DEG, -0.2 * DEG), (0.2 * DEG, 0.45 * DEG)], "rad", "bias of the alpha sensor"),
}
# The control an ARES control effect is drawn on: the elevator only; its identification scripts move the
# aileron by 1 deg, which changes Cl by about 2 noise levels at 1.25 effectiveness, too little to name a
# cause (found on a drawn 1.25 aileron: "not significant").
ARES_CONTROLS = ("elevator",)
FOREIGN = {"periodic_moment": ([(2.0e-4, 4.0e-4)], "-", "amplitude of a Cm oscillation in time (not in any library)")}


@dataclass
class HiddenEffect:
    """A drawn effect: kind, size (SI) and, for control effects, the control."""

    kind: str
    size: float
    control: str = None
    extra: dict = field(default_factory=dict)

    def to_dict(self):
        return asdict(self)


def draw(rng, kinds=None, controls=("elevator", "aileron"), family=None):
    """Draw one effect from a family (the EFTV's by default; all kinds), uniformly in kind and size."""
    own = FAMILY if family is None else family
    family = {**own, **FOREIGN}
    kinds = list(kinds or own)
    kind = kinds[int(rng.integers(len(kinds)))]
    ranges = family[kind][0]
    lo, hi = ranges[int(rng.integers(len(ranges)))]
    effect = HiddenEffect(kind, float(rng.uniform(lo, hi)))
    if kind == "control_effectiveness":
        effect.control = str(controls[int(rng.integers(len(controls)))])
        if own is FAMILY and effect.control == "aileron" and effect.size > 1.0:
            # more roll authority than designed drives the EFTV's roll loop towards a limit cycle at Mach 2:
            # the family keeps to losses of effectiveness on the aileron
            effect.size = float(rng.uniform(0.6, 0.8))
    if kind == "control_delay":
        effect.control = "elevator"
    if kind == "periodic_moment":
        effect.extra = {"period_s": float(rng.uniform(3.0, 6.0)), "phase_rad": float(rng.uniform(0, 2 * np.pi))}
    return effect


# ------------------------------------------------------------------ XML edits
def _parse(path):
    return etree.parse(str(path), etree.XMLParser(remove_blank_text=False))


def _write(tree, path):
    tree.write(str(path), xml_declaration=True, encoding="utf-8")


def _axis(aero, name):
    return next(a for a in aero.iter("axis") if a.get("name") == name)


def _add_function(aero_tree, axis, name, note, factors, value_xml):
    fn = etree.SubElement(_axis(aero_tree.getroot(), axis), "function", name=name)
    etree.SubElement(fn, "description").text = f"HIDDEN TRUTH EFFECT (test data only): {note}"
    product = etree.SubElement(fn, "product")
    for factor in factors:
        etree.SubElement(product, "property").text = factor
    product.append(etree.fromstring(value_xml))


QSC = ["aero/qbar-psf", "metrics/Sw-sqft", "metrics/cbarw-ft"]
CONTROL_PROPERTY = {"elevator": "fcs/elevator-pos-rad", "aileron": "fcs/aileron-pos-rad"}


def make_truth_root(source_root, target_root, aircraft, effect, dt_s=1.0 / 120.0):
    """Copy a JSBSim root and build the effect into the copy.

    Parameters
    ----------
    source_root, target_root : path
    aircraft : str
        The aircraft to modify (its ``aircraft/NAME`` folder, systems/ and scripts/ are copied).
    effect : HiddenEffect
    dt_s : float
        Frame time of the scripts [s] (the delay line counts frames).

    Returns
    -------
    pathlib.Path
        The new root.
    """
    source_root, target_root = Path(source_root), Path(target_root)
    for folder in ("aircraft", "systems", "scripts", "engine"):
        if (source_root / folder).is_dir():
            shutil.copytree(source_root / folder, target_root / folder, dirs_exist_ok=True)
    folder = target_root / "aircraft" / aircraft
    aero_path = folder / f"{aircraft}_aero.xml"
    aircraft_path = folder / f"{aircraft}.xml"
    kind, size = effect.kind, effect.size
    if kind == "pitch_damping":
        tree = _parse(aero_path)
        _add_function(tree, "PITCH", "aero/coefficient/hidden_Cm_qhat", f"dCm/dqhat = {size:.6g}",
                      QSC + ["aero/ci2vel", "velocities/q-rad_sec"], f"<value>{size:.10g}</value>")
        _write(tree, aero_path)
    elif kind == "cm_alpha":
        tree = _parse(aero_path)
        _add_function(tree, "PITCH", "aero/coefficient/hidden_Cm_alpha", f"dCm/dalpha = {size:.6g}",
                      QSC + ["aero/alpha-rad"], f"<value>{size:.10g}</value>")
        _write(tree, aero_path)
    elif kind == "periodic_moment":
        tree = _parse(aero_path)
        period, phase = effect.extra.get("period_s", 4.0), effect.extra.get("phase_rad", 0.0)
        omega = 2 * math.pi / period
        _add_function(tree, "PITCH", "aero/coefficient/hidden_Cm_periodic",
                      f"dCm = {size:.6g} sin({omega:.6g} t + {phase:.6g})", QSC,
                      f"<product><value>{size:.10g}</value><sin><sum><product><value>{omega:.10g}</value>"
                      f"<property>simulation/sim-time-sec</property></product><value>{phase:.10g}</value></sum>"
                      f"</sin></product>")
        _write(tree, aero_path)
    elif kind == "control_effectiveness":
        tree = _parse(aero_path)
        prop = CONTROL_PROPERTY[effect.control]
        for fn in tree.iter("function"):
            if any((v.text or "").strip() == prop for v in fn.iter("independentVar")):
                fn.find("product").append(etree.fromstring(f"<value>{size:.10g}</value>"))
        _write(tree, aero_path)
    elif kind == "control_delay":
        frames = max(1, int(round(size / dt_s)))
        effect.extra["frames"] = frames
        prop = CONTROL_PROPERTY[effect.control]
        delayed = f"hidden/{effect.control}-delayed-rad"
        # stage k holds the control's value of k frames ago: stage 0 reads the current value (the actuators
        # run earlier in the frame) and is computed last, so each other stage still sees its predecessor's
        # previous value; the realised delay is frames * dt
        names = [f"hidden/{effect.control}-stage-{k}" for k in range(frames + 1)]
        stages = "".join(
            f'<fcs_function name="{names[k]}"><function><property>{names[k - 1] if k else prop}</property>'
            f'</function></fcs_function>' for k in range(frames, -1, -1))
        effect.extra["delay_s"] = frames * dt_s
        system = etree.fromstring(
            f'<system name="hidden_delay"><channel name="delay-line">{stages}'
            f'<fcs_function name="{delayed}"><function><property>{names[frames]}</property>'
            f'</function></fcs_function></channel></system>')
        (target_root / "systems" / "hidden_delay.xml").write_bytes(etree.tostring(system, xml_declaration=True, encoding="utf-8"))
        tree = _parse(aircraft_path)
        aero_element = tree.getroot().find("aerodynamics")
        aero_element.addprevious(etree.fromstring('<system file="hidden_delay"/>'))
        _write(tree, aircraft_path)
        tree = _parse(aero_path)
        for var in tree.iter("independentVar"):
            if (var.text or "").strip() == prop:
                var.text = delayed
        _write(tree, aero_path)
    elif kind == "cg_shift":
        tree = _parse(aircraft_path)
        cg = next(loc for loc in tree.iter("location") if loc.get("name") == "CG")
        unit = cg.get("unit", "IN")
        per_metre = {"M": 1.0, "IN": 1.0 / 0.0254, "FT": 1.0 / 0.3048}[unit]
        x = cg.find("x")
        x.text = f" {float(x.text) + size * per_metre:.10g} "
        _write(tree, aircraft_path)
    elif kind == "alpha_sensor_bias":
        path = target_root / "systems" / f"{aircraft}_sensors.xml"
        tree = _parse(path)
        for prop in tree.iter("property"):
            if (prop.text or "").strip() == "systems/sensors/bias/alpha_rad":
                prop.set("value", f"{size:.10g}")
        _write(tree, path)
    else:
        raise ValueError(f"unknown hidden effect '{kind}'")
    return target_root
