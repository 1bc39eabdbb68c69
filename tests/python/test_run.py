"""felis.load / felis.run / Result against the `felis run` command on the same scenario."""

import csv
import subprocess

import numpy as np

import felis

SHORT = {"duration": 1.5, "output.plots": False}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return header, [[float(cell) for cell in row] for row in body]


def test_run_is_bit_for_bit_the_cli(tmp_path, felis_bin, walk, root):
    cli_dir = tmp_path / "cli"
    sets = []
    for key, value in SHORT.items():
        sets += ["--set", f"{key}={str(value).lower() if isinstance(value, bool) else value}"]
    subprocess.run(
        [str(felis_bin), "run", walk, "--no-render", "--out", str(cli_dir)] + sets,
        check=True, cwd=root, capture_output=True)
    header, rows = read_csv(cli_dir / "timeseries.csv")

    result = felis.run(walk, overrides=SHORT)
    assert result.columns == header
    series = result.timeseries
    assert list(series) == header
    for c, name in enumerate(header):
        expected = np.array([row[c] for row in rows])
        assert series[name].dtype == np.float64
        # Exact: the CSV holds each double's shortest round-trip text.
        assert np.array_equal(series[name], expected), name

    # write() gives the same files as `felis run --no-render`, byte for byte.
    py_dir = tmp_path / "py"
    result.write(py_dir)
    for name in ("timeseries.csv", "summary.yaml"):
        assert (py_dir / name).read_bytes() == (cli_dir / name).read_bytes(), name


def test_summary_has_the_summary_yaml_keys_and_values(tmp_path, walk):
    result = felis.run(felis.load(walk, overrides=SHORT))
    result.write(tmp_path)
    lines = (tmp_path / "summary.yaml").read_text().splitlines()
    top_keys = [line.split(":")[0] for line in lines if line and not line.startswith(" ")]
    summary = result.summary
    assert list(summary) == top_keys
    assert summary["scenario"] == "walk"
    assert summary["duration"] == 1.5
    assert summary["steps"] == 1500  # duration / timestep
    assert set(summary["duty_factor"]) == {"LF", "RF", "LH", "RH"}
    # The torso's distance is the recorded torso_x travel (not fallen, so to the last sample).
    x = result.timeseries["torso_x"]
    assert summary["fell"] is False
    assert summary["distance"] == x[-1] - x[0]


def test_overrides_follow_set(walk):
    scenario = felis.load(walk, overrides={"duration": 0.25, "controller.cpg.period": 0.9})
    assert scenario.overrides == ["duration=0.25", "controller.cpg.period=0.9"]
    assert scenario.duration == 0.25
    # More overrides at run time reload the file with both.
    result = felis.run(scenario, overrides={"duration": 0.1})
    assert result.summary["steps"] == 100


def test_to_pandas(walk):
    pandas = __import__("pytest").importorskip("pandas")
    frame = felis.run(walk, overrides={"duration": 0.1}).to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns)[:2] == ["t", "torso_x"]
    assert len(frame) == 100 // 5 + 1  # a sample every record_every = 5 steps, and t = 0


def test_render_keeps_the_pictures_for_write(tmp_path):
    overrides = {"duration": 0.3, "output.snapshots": True}
    felis.run("configs/stand.yaml", overrides=overrides).write(tmp_path / "plain")
    assert not (tmp_path / "plain" / "snapshots.png").exists()  # as --no-render
    rendered = felis.run("configs/stand.yaml", overrides=overrides, render=True)
    rendered.write(tmp_path / "pictures")
    png = (tmp_path / "pictures" / "snapshots.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
