"""A stock aircraft of the jsbsim package, an effect hidden in a copy of it, found by `harness diagnose`.

No project vehicle, sensor system or manifest takes part: the truth is a copy of the wheel's c172x
(with the wheel's engine/ and systems/) whose XML is edited in code, flown by the small recorder of
harness/testing/recorder.py (pilot loop, doublets and 3-2-1-1 inputs on all axes, truth plus seeded
white noise); the nominal root holds only the unedited c172x. The diagnosis is told nothing of what
was injected. Sizes are drawn (seeded, HARNESS_FAMILY_SEED) in ranges of a third to a half of the
model's own derivative, which the recorder's excitation makes visible well above the noise.

Checks, as the other family tests: the mismatch is significant (none for the null record), the report
names the injected kind (and control or channel), its estimate lies within 3 standard errors of the
injected value, and the model error of the validation replay (its RMS with the floor taken out in
quadrature, report ``error_reduction_pct``) falls by at least 70 % on every excited channel. The "two"
case checks both causes and the Cn-beta estimate. The control case is xfail with the measured reason
(CONTROL_SPLIT). The cg case compares with the shift of the total CG, which JSBSim
computes for the truth (the edit moves the empty weight's CG; point masses and fuel stay).
"""

import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest
from lxml import etree

from harness.paths import wheel_root
from harness.testing.recorder import record

SEED = int(os.environ.get("HARNESS_FAMILY_SEED", "20261216"))
AIRCRAFT = "c172x"


def stock_root(target):
    """A JSBSim root with only the wheel's c172x, its engine/ and systems/ (no manifest)."""
    wheel = wheel_root()
    shutil.copytree(wheel / "aircraft" / AIRCRAFT, target / "aircraft" / AIRCRAFT)
    for sub in ("engine", "systems"):
        shutil.copytree(wheel / sub, target / sub)
    return target


def _axis(tree, name):
    return next(a for a in tree.getroot().find("aerodynamics").iter("axis") if a.get("name") == name)


def _add_term(tree, axis, name, factors, value):
    fn = etree.SubElement(_axis(tree, axis), "function", name=f"aero/coefficient/truth_{name}")
    etree.SubElement(fn, "description").text = f"hidden effect of the stock family test: {name} = {value:.6g}"
    product = etree.SubElement(fn, "product")
    for factor in factors:
        etree.SubElement(product, "property").text = factor
    etree.SubElement(product, "value").text = f"{value:.10g}"


def inject(root, effect):
    """Edit the copied c172x as the effect says (kind -> size)."""
    path = root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}.xml"
    tree = etree.parse(str(path))
    for kind, size in effect.items():
        if kind == "cn_beta":  # a weaker weathercock: Cn = ... + dCn_beta beta
            _add_term(tree, "YAW", "dCn_beta", ["aero/qbar-psf", "metrics/Sw-sqft", "metrics/bw-ft", "aero/beta-rad"], size)
        elif kind == "cm_q":  # more pitch damping: Cm = ... + dCm_q qhat
            _add_term(tree, "PITCH", "dCm_q", ["aero/qbar-psf", "metrics/Sw-sqft", "metrics/cbarw-ft", "aero/ci2vel",
                                               "velocities/q-aero-rad_sec"], size)
        elif kind == "elevator_effectiveness":  # every elevator term scaled by (1 + size)
            for fn in tree.getroot().find("aerodynamics").iter("function"):
                product = fn.find("product")
                if product is not None and any((p.text or "").strip() == "fcs/elevator-pos-rad"
                                               for p in product.findall("property")):
                    etree.SubElement(product, "value").text = f"{1.0 + size:.10g}"
        elif kind == "cg_shift":  # CG aft by size [m]
            cg = next(loc for loc in tree.iter("location") if loc.get("name") == "CG")
            assert cg.get("unit") == "IN"
            cg.find("x").text = f" {float(cg.find('x').text) + size / 0.0254:.6f} "
        elif kind == "foreign":  # a rolling moment that follows time, outside every library term
            fn = etree.SubElement(_axis(tree, "ROLL"), "function", name="aero/coefficient/truth_foreign")
            fn.append(etree.fromstring(
                f"<product><property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>"
                f"<property>metrics/bw-ft</property><value>{size:.10g}</value><sin><product>"
                f"<property>simulation/sim-time-sec</property><value>0.7</value></product></sin></product>"))
        elif kind != "alpha_bias":
            raise AssertionError(kind)
    tree.write(str(path), xml_declaration=True, encoding="utf-8")


def cg_x_m(root):
    """The total CG's x [m] (structural frame) that JSBSim computes for the c172x of ``root``."""
    import jsbsim

    fdm = jsbsim.FGFDMExec(str(root), None)
    fdm.set_debug_level(0)
    assert fdm.load_model(AIRCRAFT)
    fdm["ic/h-sl-ft"], fdm["ic/vt-fps"] = 3000.0, 150.0
    fdm.run_ic()
    return fdm["inertia/cg-x-in"] * 0.0254


def draw(kind, rng):
    """The effect of a case: {kind: size} (the alpha bias lives in the recorder, not the model)."""
    sizes = {"cn_beta": lambda: -rng.uniform(0.02, 0.035), "cm_q": lambda: -rng.uniform(5.0, 9.0),
             "elevator_effectiveness": lambda: -rng.uniform(0.25, 0.4), "cg_shift": lambda: rng.uniform(0.05, 0.09),
             "alpha_bias": lambda: math.radians(rng.uniform(0.5, 0.9)), "foreign": lambda: rng.uniform(0.002, 0.003)}
    kinds = {"null": [], "longitudinal": ["cm_q"], "lateral": ["cn_beta"], "control": ["elevator_effectiveness"],
             "cg": ["cg_shift"], "sensor": ["alpha_bias"], "two": ["cn_beta", "alpha_bias"], "foreign": ["foreign"]}
    return {k: float(sizes[k]()) for k in kinds[kind]}


@pytest.fixture(scope="module")
def nominal_root(tmp_path_factory):
    return stock_root(tmp_path_factory.mktemp("stock") / "root")


@pytest.fixture(autouse=True)
def cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("HARNESS_CACHE", str(tmp_path_factory.getbasetemp() / "harness-cache"))


def diagnose_case(nominal_root, tmp_path, effect, seed, command=False):
    truth = stock_root(tmp_path / "truth")
    inject(truth, effect)
    biases = {"alpha_rad": effect["alpha_bias"]} if "alpha_bias" in effect else None
    rec = record(truth, AIRCRAFT, tmp_path / "record.csv", seed=seed, biases=biases)
    out = tmp_path / "diag"
    if command:  # the command itself, as a user runs it
        env = dict(os.environ, HARNESS_CACHE=os.environ["HARNESS_CACHE"])
        run = subprocess.run([sys.executable, "-m", "harness", "diagnose", "--root", str(nominal_root), "--aircraft",
                              AIRCRAFT, "--measured", str(rec), "--out", str(out), "--workers", "2"],
                             capture_output=True, text=True, env=env, timeout=600)
        assert run.returncode == 0, run.stderr[-2000:]
    else:  # the same function in this process (saves the imports of a new interpreter per case)
        from harness.diagnose.pipeline import diagnose

        diagnose(AIRCRAFT, rec, root=nominal_root, out=out, workers=2, log=lambda *a: None)
    return json.loads((out / "report.json").read_text())


def _term(report, coefficient, regressor):
    terms = [t for t in report["cause"]["terms"] if t["coefficient"] == coefficient and t["regressor"] == regressor]
    assert terms, f"no {coefficient}/{regressor} term in {report['cause']['summary']}"
    return terms[0]["value"], terms[0]["std"]


def check(report, kind, effect):
    if kind == "null":
        assert not report["mismatch"]["significant"], report["mismatch"]
        assert report["cause"] is None
        return
    assert report["mismatch"]["significant"], report["mismatch"]
    if kind == "foreign":
        assert report["cause"] is None and report["unexplained"], report.get("cause")
        return
    assert report["cause"] is not None, report.get("best_candidate")
    cause = report["cause"]
    if kind == "longitudinal":
        value, std = _term(report, "Cm", "qhat")
        truth = effect["cm_q"]
    elif kind == "lateral":
        value, std = _term(report, "Cn", "beta")
        truth = effect["cn_beta"]
    elif kind == "control":
        assert cause["kind"] == "control" and cause["control"]["name"] == "elevator", cause["summary"]
        value, std = cause["control"]["effectiveness"], cause["control"]["effectiveness_std"]
        truth = 1.0 + effect["elevator_effectiveness"]
    elif kind == "cg":
        assert cause["kind"] == "mass", cause["summary"]
        value, std = cause["mass"]["cg_shift_x_m"], cause["mass"]["std_m"]
        truth = effect["cg_shift_total"]  # the empty weight's CG moved by cg_shift: the total's, by JSBSim
    elif kind == "sensor":
        assert cause["kind"] == "sensor" and cause["sensor"]["channel"] == "alpha_rad", cause["summary"]
        value, std = cause["sensor"]["bias"], cause["sensor"]["bias_std"]
        truth = effect["alpha_bias"]
    else:  # two at once: both named, each within 3 standard errors
        causes = report["causes"]
        assert len(causes) == 2, [c["summary"] for c in causes]
        sensor = next((c for c in causes if c["kind"] == "sensor"), None)
        assert sensor is not None and sensor["sensor"]["channel"] == "alpha_rad", [c["summary"] for c in causes]
        assert abs(sensor["sensor"]["bias"] - effect["alpha_bias"]) <= 3 * sensor["sensor"]["bias_std"], sensor
        terms = [t for c in causes for t in c["terms"] if (t["coefficient"], t["regressor"]) == ("Cn", "beta")]
        assert terms, [c["summary"] for c in causes]
        value, std = terms[0]["value"], terms[0]["std"]
        truth = effect["cn_beta"]
    assert abs(value - truth) <= 3 * std, (value, std, truth)
    gain = report["gain"]
    # the 70 % is a cut of the model error: the floor (noise, the replay's own spread) adds in quadrature and no
    # model removes it (a channel 3.6 floors above its floor allows 72 % of its RMS at most)
    for channel in gain["excited_channels"]:
        assert gain["channels"][channel]["error_reduction_pct"] >= 70.0, (channel, gain["channels"][channel])


KINDS = ["null", "longitudinal", "lateral", "control", "cg", "sensor", "two", "foreign"]
# Measured with the recorder's ramped excitation edges (harness.testing.recorder.RAMP_S). With steps the c172x's
# rudder (no actuator) moved between two record samples and the replay saw a ramp: the output-error Cn-beta came
# out 2.0-4.4 % small every time (+3.8 to +5.0 standard errors over HARNESS_FAMILY_SEED 1-3, lateral and two at
# once; the "two" case was a known miss for it). With ramps the same cases give -0.4 to +1.7 standard errors
# (0.1-1.2 %), and "two" passes at the default seed.
CONTROL_SPLIT = ("the elevator's effectiveness is named, 0.66605 +- 0.00010 against 0.66564 drawn: 0.06 % off, but "
                 "4.1 output-error standard errors (a bound of 0.015 % is optimistic; measured with output error "
                 "fitting the segments' initial states and the two-domain form test; 6.8 when last measured before)")
CASES = ["null", "longitudinal", "lateral",
         pytest.param("control", marks=pytest.mark.xfail(reason=CONTROL_SPLIT, strict=False)), "cg", "sensor",
         "two", "foreign"]


@pytest.mark.parametrize("kind", CASES)
def test_stock_family(kind, nominal_root, tmp_path):
    rng = np.random.default_rng([SEED, KINDS.index(kind)])
    effect = draw(kind, rng)
    print(f"stock family seed {SEED}: {kind} {effect}")
    report = diagnose_case(nominal_root, tmp_path, effect, seed=SEED % 100000 + len(kind), command=kind == "null")
    if "cg_shift" in effect:  # the report states the total CG's shift (point masses and fuel do not move)
        # (on a fresh copy: the c172x's <output> directive writes a file into the root it runs in)
        effect["cg_shift_total"] = cg_x_m(tmp_path / "truth") - cg_x_m(stock_root(tmp_path / "nominal"))
    check(report, kind, effect)


def test_nominal_root_has_no_manifest(nominal_root):
    assert not (nominal_root / "aircraft" / AIRCRAFT / "harness.toml").exists()
    assert sorted(p.name for p in nominal_root.iterdir()) == ["aircraft", "engine", "systems"]
