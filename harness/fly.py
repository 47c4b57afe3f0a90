"""Fly an experiment and write its flight record from the sensor outputs.

The record holds what the instrumentation measured (the vehicle manifest's
``[record]`` columns, sampled at its rate), not the true states, so it can be
treated exactly like measured flight data. Its sidecar names the simulator, the
script, the root and a digest of the model files, so that truth data made from a
modified copy of the repository can be told apart from the nominal model. The script and the root
are written relative to the record's folder (a record flown inside a repository and committed with
it names no path of the machine that flew it), absolute only where no relative path exists.
"""

import hashlib
import os
from pathlib import Path

import jsbsim

from harness.errors import InputError
from harness.record import write_record
from harness.run import RunResult, _loop, open_script
from harness.vehicle import Channel


def model_digest(root, aircraft):
    """SHA-256 over the aircraft folder and the systems/ and engine/ files [hex]."""
    digest = hashlib.sha256()
    root = Path(root)
    files = sorted((root / "aircraft" / aircraft).glob("*.xml")) + sorted((root / "systems").glob("*.xml"))
    files += sorted((root / "engine").glob("*.xml")) if (root / "engine").is_dir() else []
    for path in files:
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def fly(script, root=None, seed=None, properties=None, end_time_s=None):
    """Fly a script and return its flight record as a DataFrame (see :func:`fly_result`)."""
    record, meta = fly_result(script, root, seed, properties, end_time_s)
    return record.data, meta


def fly_result(script, root=None, seed=None, properties=None, end_time_s=None):
    """Fly a script and return its flight record as arrays (no pandas: `harness fly` starts fast).

    Parameters
    ----------
    script : str or pathlib.Path
    root : str or pathlib.Path, optional
        JSBSim root; a modified copy of the repository makes truth data.
    seed : int, optional
        Seed of the sensor noise (default: the script's).
    properties : dict, optional
        ``{property: value}`` set before the initial conditions.
    end_time_s : float, optional

    Returns
    -------
    record : harness.run.RunResult
        The record: ``columns`` (``time_s`` and the manifest's record columns, SI) and ``values``;
        ``record.data`` is it as a pandas DataFrame.
    meta : dict
        Sidecar fields: vehicle, rate_hz, seed, source.
    """
    import tempfile

    with tempfile.TemporaryDirectory(prefix="harness-fly-") as scratch:
        fdm, info = open_script(script, root, seed, properties, output_dir=scratch)
        vehicle = info["vehicle"]
        if not vehicle.record:
            raise InputError(f"{vehicle.manifest_path}: no [record.columns] table, expected the sensor outputs to record")
        channels = [Channel("time_s", "simulation/sim-time-sec", 1.0)] + list(vehicle.record)
        result = _loop(fdm, info, channels, vehicle.record_rate_hz or 40.0, end_time_s, seed)
    # The t = 0 sample precedes the first computed accelerations (run_ic holds them at zero).
    record = RunResult(result.columns, result.values[1:], result.meta)
    meta = {
        "vehicle": info["aircraft"],
        "rate_hz": round(result.meta["rate_hz"], 6),
        "seed": seed,
        "source": {
            "simulator": f"JSBSim {jsbsim.__version__}",
            "script": result.meta["script"],
            "root": str(info["root"]),
            "model_sha256": model_digest(info["root"], info["aircraft"]),
            "properties": dict(properties or {}),
            "end_reason": result.meta["end_reason"],
        },
    }
    return record, meta


def portable_source(source, out):
    """The sidecar's ``source`` with its script and root relative to the folder of the record ``out``."""
    base = Path(out).resolve().parent
    portable = dict(source)
    for key in ("script", "root"):
        try:
            portable[key] = os.path.relpath(Path(source[key]).resolve(), base)
        except ValueError:  # another drive (Windows): no relative path
            portable[key] = str(source[key])
    return portable


def fly_to_file(script, out, root=None, seed=None, properties=None, end_time_s=None):
    """:func:`fly` and write the record and its sidecar; returns (path, data, meta)."""
    record, meta = fly_result(script, root, seed, properties, end_time_s)
    path = write_record(record, out, meta["vehicle"], meta["rate_hz"], seed=seed,
                        source=portable_source(meta["source"], out))
    return path, record.data, meta
