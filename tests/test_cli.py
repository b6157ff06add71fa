"""The command line runs the engine from parameters and reports bad input without a traceback."""

from __future__ import annotations

import polars as pl

from wheelwear.cli import main


def test_slow_command_writes_histories(tmp_path, capsys):
    out = tmp_path / "history.csv"
    status = main(["slow", "--harmonics", "6", "--distance-km", "20000", "--outputs", "5", "--quiet", "--out", str(out)])
    assert status == 0
    frame = pl.read_csv(out)
    assert set(frame["field"].unique()) == {"C", "D"}
    assert frame["distance_km"].max() == 20000.0
    assert "peak_to_trough_m" in capsys.readouterr().out


def test_bad_input_is_an_error_message(tmp_path, capsys):
    status = main(["slow", "--harmonics", "6", "--speed", "-3", "--quiet"])
    assert status == 2
    assert "speed = -3" in capsys.readouterr().err
