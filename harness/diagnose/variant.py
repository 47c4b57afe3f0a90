"""The nominal model with a list of causes, flown against a record: ``simulate(theta) -> (N, ny)``.

Picklable (output error sends it to worker processes, each with its own scratch JSBSim root). The
causes are templates (:class:`harness.diagnose.cause.Cause`); ``theta`` holds the values of all their
parameters, in the order of :attr:`CausesReplay.names`. Sensor causes need no XML: the replay reads
the model's outputs through them.

A variant is written once per process, not once per replay. Aero terms and control effectiveness
factors are read from properties of the variant (:func:`harness.diagnose.extend.write_variant`,
``parameters``), set when the model is loaded, so one variant serves every value of them; and
every such term or factor asked for in a process stays in its variant, at zero increment and factor
one, which add nothing, so that one variant also serves every set of causes the selection tries.
Each replay still loads a fresh JSBSim executive from it: a replay is the same, bit for bit, whatever
was flown before it (an executive flown again keeps rounding-level traces of its earlier initial
conditions). The delay of a control and a CG shift change the variant's structure; they are
written per value, as before. The numbers a property holds are the ones the XML would have said
(10 significant digits), so a replay is the one a variant written with constants gives.
"""

import copy
import multiprocessing.util
import os
import shutil
import tempfile
from collections import OrderedDict

import numpy as np

from harness.diagnose.cause import Cause
from harness.diagnose.extend import write_variant
from harness.diagnose.replay import SEGMENT_S, replay
from harness.errors import HarnessError
from harness.static import StaticModel

__all__ = ["CausesReplay", "replay_many", "replays_flown", "variants_written"]

PARAMETRIC = ("aero", "control_effectiveness")  # kinds whose number is a property of the variant
MAX_EXACT = 4  # variants with a structural cause (delay, CG shift) kept per process


def _constant(number):
    """The number as the variant's XML writes it (10 significant digits)."""
    return float(f"{number:.10g}")


def parameter_property(cause, name):
    """The property of the variant that holds parameter ``name`` of a parametric ``cause``."""
    if cause.kind == "aero":
        coefficient, term = name.split(":")
        return f"aero/identified/parameter/{coefficient}-{term}"
    return f"aero/identified/parameter/{cause.control}-effectiveness-factor"


class _Variants:
    """The variants written in this process: one growing parametric variant per nominal model, and
    a few with structural causes. Scratch folders are removed when the process ends (pool workers too)."""

    def __init__(self):
        self.pid = os.getpid()
        self.scratch = tempfile.mkdtemp(prefix="harness-oe-")
        multiprocessing.util.Finalize(self, shutil.rmtree, args=(self.scratch, True), exitpriority=0)
        self.count = 0
        self.union = {}  # base key -> (elements {name: Cause}, root, variant)
        self.exact = OrderedDict()  # (base key, elements, structure) -> (root, variant)
        self.writes = 0

    def _write(self, sim, causes, parameters):
        self.count += 1
        root = os.path.join(self.scratch, f"root-{self.count}")
        info = write_variant(sim.source_root, root, sim.aircraft, causes, sim.mach_property,
                             sim.control_properties, dt_s=sim.dt_s, sensor_properties=sim.sensor_properties,
                             parameters=parameters)
        self.writes += 1
        return root, info["variant"]

    def model(self, sim, causes):
        """``(root, variant)`` of a variant holding ``causes``; the parametric ones read their properties."""
        base = (sim.source_root, sim.aircraft, sim.mach_property, tuple(sorted(sim.control_properties.items())),
                sim.dt_s, tuple(sorted(sim.sensor_properties.items())))
        needed = {}
        for c in causes:
            if c.kind in PARAMETRIC:
                for name in c.values:
                    needed[name] = Cause(c.kind, {name: 0.0}, control=c.control, channel=c.channel)
        structural = [c for c in causes if c.kind not in PARAMETRIC]
        if structural:
            key = (base, tuple(sorted(needed)),
                   tuple((c.kind, c.control, c.channel, tuple(sorted(c.values.items()))) for c in structural))
            if key not in self.exact:
                parameters = {n: parameter_property(c, n) for n, c in needed.items()}
                self.exact[key] = self._write(sim, list(needed.values()) + structural, parameters)
                while len(self.exact) > MAX_EXACT:
                    old_root, _ = self.exact.popitem(last=False)[1]
                    shutil.rmtree(old_root, ignore_errors=True)
            self.exact.move_to_end(key)
            return self.exact[key]
        elements, root, variant = self.union.get(base, ({}, None, None))
        if root is None or not set(needed) <= set(elements):
            elements = {**elements, **needed}
            parameters = {n: parameter_property(c, n) for n, c in elements.items()}
            new_root, variant = self._write(sim, list(elements.values()), parameters)
            if root is not None:
                shutil.rmtree(root, ignore_errors=True)
            root = new_root
            self.union[base] = (elements, root, variant)
        return root, variant


_VARIANTS = None


def _variants():
    global _VARIANTS
    if _VARIANTS is None or _VARIANTS.pid != os.getpid():  # a forked worker writes its own
        _VARIANTS = _Variants()
    return _VARIANTS


def variants_written():
    """How many variants this process has written (a measure for the tests and the cost benchmark)."""
    return 0 if _VARIANTS is None or _VARIANTS.pid != os.getpid() else _VARIANTS.writes


_FLOWN = {"pid": None, "count": 0}


def replays_flown():
    """How many replays this process has flown (:class:`CausesReplay` calls; the cost benchmark's count)."""
    return _FLOWN["count"] if _FLOWN["pid"] == os.getpid() else 0


def _count_replay():
    if _FLOWN["pid"] != os.getpid():
        _FLOWN.update(pid=os.getpid(), count=0)
    _FLOWN["count"] += 1


class CausesReplay:
    """Replay of the nominal model extended by ``causes`` with parameters ``theta``.

    Parameters
    ----------
    records : harness.diagnose.records.Records
    causes : list of Cause
        Templates (their values are replaced by ``theta``).
    data : pandas.DataFrame
        The record to replay.
    states : pandas.DataFrame
        Initial states of the segments.
    segment_s : float
        Replay segment length [s].
    """

    def __init__(self, records, causes, data, states, segment_s=SEGMENT_S):
        self.source_root = str(records.root)
        self.aircraft = records.aircraft
        self.templates = [Cause(c.kind, dict(c.values), control=c.control, channel=c.channel) for c in causes]
        self.names = [f"{i}|{n}" for i, c in enumerate(self.templates) for n in c.values]
        self.data = data
        self.states = states
        self.rate_hz = records.rate_hz
        self.controls = list(records.vehicle.controls)
        self.channels = list(records.channels)
        self.mach_property = records.vehicle.mach_property
        self.control_properties = dict(records.control_properties or {})
        self.sensor_properties = dict(records.sensor_properties or {})
        self.dt_s = records.dt_s
        self.segment_s = segment_s

    def causes(self, theta):
        """The causes with the values ``theta``."""
        theta = np.asarray(theta, dtype=float)
        out, k = [], 0
        for c in self.templates:
            values = {}
            for n in c.values:
                values[n] = float(theta[k])
                k += 1
            out.append(Cause(c.kind, values, control=c.control, channel=c.channel))
        return out

    def model(self, causes):
        """A freshly loaded model extended by ``causes`` (sensor causes: the nominal model)."""
        written = [c for c in causes if not c.kind.startswith("sensor")]
        if not written:
            return StaticModel(self.aircraft, self.source_root)
        root, variant = _variants().model(self, written)
        values = {}
        for c in written:
            if c.kind in PARAMETRIC:
                for name, value in c.values.items():
                    values[parameter_property(c, name)] = _constant(value if c.kind == "aero" else 1.0 + value)
        return StaticModel(variant, root, properties=values)

    @staticmethod
    def sensors(causes):
        out = {}
        for c in causes:
            if c.kind in ("sensor_bias", "sensor_scale"):
                bias, scale = out.get(c.channel, (0.0, 1.0))
                value = next(iter(c.values.values()))
                out[c.channel] = (value, scale) if c.kind == "sensor_bias" else (bias, 1.0 + value)
        return out or None

    def __call__(self, theta):
        _count_replay()
        causes = self.causes(theta)
        result = replay(self.model(causes), self.data, self.rate_hz, self.controls, channels=self.channels,
                        sensors=self.sensors(causes), segment_s=self.segment_s, states=self.states)
        return result.outputs[self.channels].to_numpy(dtype=float)

    def with_states(self, states):
        """The same replay flown from other initial states (a DataFrame like ``states``)."""
        return self._with(states=states)

    def with_data(self, data):
        """The same replay driven by another copy of the record (its inputs changed, e.g. noise added)."""
        return self._with(data=data)

    def without_causes(self):
        """The same replay of the nominal model."""
        return self._with(templates=[], names=[])

    def nominal(self):
        """The nominal model's replay."""
        return CausesReplay.__call__(self.without_causes(), [])

    def _with(self, **attributes):
        other = copy.copy(self)
        other.__dict__.update(attributes)
        return other


def _replay_set(job):
    sim, theta = job
    try:
        return sim(theta)
    except (HarnessError, ValueError) as error:  # a replay diverged, a variant not writable
        return error


def replay_many(records, cause_sets, data, states, executor=None, segment_s=SEGMENT_S):
    """Replay the nominal model extended by each set of causes (at their values), in order.

    Parameters
    ----------
    records : harness.diagnose.records.Records
    cause_sets : list of list of Cause
    data, states : pandas.DataFrame
        The record and its segments' initial states.
    executor : concurrent.futures.Executor, optional
        Where the replays run (``map``); default this process. Each process writes one variant
        holding every parametric term the sets ask for (in this process: before the first replay).
    segment_s : float
        Length of the replay segments [s] (:class:`CausesReplay`).

    Returns
    -------
    list
        Per set, the outputs ``(N, ny)`` or the error (HarnessError, ValueError) its replay raised.
    """
    jobs = [(CausesReplay(records, causes, data, states, segment_s), [v for c in causes for v in c.values.values()])
            for causes in cause_sets]
    union = [c for causes in cause_sets for c in causes if c.kind in PARAMETRIC]
    if union and executor is None:
        try:  # one variant for all the sets, written before the first of them is flown
            _variants().model(jobs[0][0], union)
        except (HarnessError, ValueError):
            pass  # each set then says its own error
    if executor is None:
        return [_replay_set(job) for job in jobs]
    return list(executor.map(_replay_set, jobs))
