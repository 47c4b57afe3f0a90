"""`harness fly` without pandas: the record checked and written from arrays, refused like a DataFrame."""

import subprocess
import sys

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from harness.errors import InputError
from harness.record import read_record, write_record
from harness.run import RunResult

RATE_HZ = 40.0


def _table():
    """2 s at 40 Hz of a gentle climb: time_s, alpha_rad (0.05 rad), alt_m (1000 m, 10 m/s)."""
    time_s = np.arange(80) / RATE_HZ
    return ["time_s", "alpha_rad", "alt_m"], np.column_stack([time_s, np.full(80, 0.05), 1000.0 + 10.0 * time_s])


def _bad(name):
    columns, values = _table()
    values = values.copy()
    if name == "nan":
        values[3, 1] = np.nan
    elif name == "degrees":
        values[:, 1] = 10.0  # deg in a rad column: beyond 2 pi
    elif name == "back":
        values[5, 0] = values[3, 0]
    elif name == "low":
        values[:, 2] = -1000.0
    return columns, values


@pytest.mark.parametrize("name, message", [
    ("nan", "column 'alpha_rad' has a missing or non-numeric value at row 4 (t = 0.075)"),
    ("degrees", "column 'alpha_rad' reaches 10, beyond the plausible"),
    ("back", "time_s is not strictly increasing at row 6"),
    ("low", "column 'alt_m' reaches -1000 m, below the lowest plausible -500 m"),
])
def test_an_array_table_is_refused_as_a_dataframe_is(tmp_path, name, message):
    columns, values = _bad(name)
    for kind, data in (("arrays", RunResult(columns, values)), ("frame", pd.DataFrame(values, columns=columns))):
        out = tmp_path / f"{kind}.csv"
        with pytest.raises(InputError) as error:
            write_record(data, out, "eftv", RATE_HZ)
        assert message in str(error.value) and str(out) in str(error.value)
        assert not out.exists() and not out.with_suffix(".json").exists()  # nothing left that looks valid


def test_an_array_table_reads_back_to_its_values(tmp_path):
    columns, values = _table()
    path = write_record(RunResult(columns, values), tmp_path / "r.csv", "eftv", RATE_HZ, seed=4)
    back, meta = read_record(path)
    assert list(back.columns) == columns and meta["seed"] == 4 and meta["columns"]["alt_m"] == "m"
    np.testing.assert_allclose(back.to_numpy(), values, rtol=1e-12, atol=0.0)  # written with 12 significant digits


def test_the_fly_command_does_not_import_pandas(repo_root, tmp_path):
    """The pandas import cost 0.3 s CPU, three times the fixed-overhead budget of issue 15."""
    out = tmp_path / "f.csv"
    code = ("import sys; from harness.cli import main; "
            f"rc = main(['fly', 'scripts/eftv_descent.xml', '--out', {str(out)!r}, '--seed', '3', '--end-s', '5']); "
            "print(rc, 'pandas' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], cwd=repo_root, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split()[-2:] == ["0", "False"]
    data, meta = read_record(out)
    assert meta["rate_hz"] == pytest.approx(RATE_HZ) and meta["seed"] == 3
    assert data["time_s"].iloc[-1] == pytest.approx(5.0) and len(data) == 200  # t = 0 is dropped: 0.025 .. 5.0 s
    # the sidecar names the script and the root relative to the record's folder, and they resolve
    source = meta["source"]
    assert not Path(source["root"]).is_absolute() and not Path(source["script"]).is_absolute()
    assert (out.parent / source["root"]).resolve() == repo_root.resolve()
    assert (out.parent / source["script"]).resolve() == (repo_root / "scripts/eftv_descent.xml").resolve()


def test_a_short_valid_record_is_accepted(repo_root, tmp_path):
    """A 2 s flight (80 samples, shorter than four 0.5 s averaging widths) was refused as 'alt_m climbs at
    -4.97e+04 times': the kinematic checks need derivatives that such a record cannot give without biased edges."""
    out = tmp_path / "short.csv"
    done = subprocess.run([sys.executable, "-m", "harness", "fly", "scripts/eftv_descent.xml", "--out", str(out),
                           "--seed", "3", "--end-s", "2"], cwd=repo_root, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    data, _ = read_record(out)
    assert len(data) == 80
