"""`walker-sim log info | doctor | recover | layout` on whole, killed, cut, corrupt, junk logs."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from mcap.writer import Writer
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.logs.layout import layout_for_log, load_layout
from walker_sim.logs.reader import check_log, read_json_fields
from walker_sim.logs.recorder import Recorder, object_schema
from walker_sim.runner import run_scenario
from walker_sim.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]

RUN = {"scenario_name": "demo", "model": "lipm", "seed": "3"}


def _write(path: Path, seconds: float = 2.5, finish: bool = True) -> None:
    """A small log like a run's: /com at 100 Hz, two events, a verdict."""
    with Recorder(path, RUN) as rec:
        rec.add_channel("/com", object_schema(["ref_x_m", "est_x_m"]))
        for i in range(round(seconds * 100)):
            rec.log("/com", i * 10_000_000, {"ref_x_m": i * 1e-3, "est_x_m": i * 1e-3})
            if i == 120:
                rec.event(i * 10_000_000, "push_start", "push of [50.0, 0.0] N", force_n=[50, 0, 0])
        rec.event(round(seconds * 1e9) - 10_000_000, "segment", "final_stand 3 begins")
        if finish:
            rec.finish({"status": "passed", "fell": "false", "metric.rms_cp_error_m": "0.0123456"})


KILLED_WRITER = textwrap.dedent(
    """
    import os, sys
    from pathlib import Path
    from walker_sim.logs.recorder import Recorder, object_schema
    rec = Recorder(Path(sys.argv[1]), {"scenario_name": "killed", "model": "walker", "seed": "0"})
    rec.add_channel("/com", object_schema(["est_x_m"]))
    for i in range(250):  # 2.5 s at 100 Hz; flushed every simulated second
        rec.log("/com", i * 10_000_000, {"est_x_m": i * 1e-3})
    os.kill(os.getpid(), 9)
    """
)


def _cli(*args: str | Path) -> tuple[int, str, str]:
    result = CliRunner().invoke(app, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture()
def whole(tmp_path: Path) -> Path:
    path = tmp_path / "demo.mcap"
    _write(path)
    return path


@pytest.fixture(scope="module")
def killed(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("killed") / "killed.mcap"
    result = subprocess.run([sys.executable, "-c", KILLED_WRITER, str(path)], check=False)
    assert result.returncode == -9
    return path


def test_info_of_a_whole_log(whole: Path) -> None:
    code, out, _ = _cli("log", "info", whole)
    assert code == 0
    assert out.splitlines() == [
        f"log: {whole}",
        "scenario: demo (model lipm, seed 3)",
        "duration: 2.490 s, 254 messages on 3 channels",
        "verdict: passed, walked",
        "metrics: rms_cp_error_m 0.01235",
        "channels:",
        "  topic    schema             messages   from [s]     to [s]",
        "  /com     walker_sim.com          250      0.000      2.490",
        "  /events  walker_sim.events         2      1.200      2.490",
        "  /log     foxglove.Log              2      1.200      2.490",
        "events (1 push_start, 1 segment):",
        "      1.200 s  push_start  push of [50.0, 0.0] N",
        "      2.490 s  segment     final_stand 3 begins",
    ]
    code, out, _ = _cli("log", "info", whole, "--events", "1")
    assert "events (1 push_start, 1 segment; the first 1, --all-events for all):" in out


def test_info_of_a_killed_run_says_truncated_and_what_it_holds(killed: Path) -> None:
    code, out, _ = _cli("log", "info", killed)
    assert code == 0
    lines = out.splitlines()
    # Flushes at 0, 1 and 2 s: the messages up to t = 2.00 s are on disk.
    assert lines[1:5] == [
        "scenario: killed (model walker, seed 0)",
        "duration: 2.000 s, 201 messages on 1 channel",
        "TRUNCATED: the file ends before its footer (its last chunk was never closed); it holds "
        "201 messages up to 2.000 s (everything up to the last flush); `walker-sim log recover` "
        "rewrites them into a whole file",
        "verdict: none (the run did not finish)",
    ]


@pytest.mark.parametrize("fixture", ["whole", "killed"])
def test_inspect_is_log_info(request: pytest.FixtureRequest, fixture: str) -> None:
    log: Path = request.getfixturevalue(fixture)
    info = _cli("log", "info", log, "--events", "1")
    assert info[0] == 0 and info[1].startswith(f"log: {log}\n")
    assert _cli("inspect", log, "--events", "1") == info
    assert ("TRUNCATED: the file ends before its footer" in info[1]) == (fixture == "killed")


def test_doctor_passes_a_whole_log(whole: Path) -> None:
    code, out, _ = _cli("log", "doctor", whole)
    assert (code, out) == (
        0,
        f"{whole}: ok (254 messages on 3 channels; magic, footer, summary, CRCs, timestamps, "
        "schemas, JSON and verdict checked)\n",
    )


def test_doctor_lists_what_a_killed_run_lacks(killed: Path) -> None:
    code, out, _ = _cli("log", "doctor", killed)
    assert code == 1
    assert out.splitlines() == [
        f"{killed}: 2 problem(s):",
        "  - the file ends before its footer: it was cut short after 201 messages (up to "
        "2.000 s); `walker-sim log recover` rewrites what it holds",
        "  - no 'walker_sim.verdict' metadata record: the run did not finish",
    ]


def test_a_log_with_its_last_bytes_cut_off(whole: Path, tmp_path: Path) -> None:
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(whole.read_bytes()[:-200])  # footer and part of the summary gone
    code, out, _ = _cli("log", "info", cut)
    assert code == 0
    assert (
        "TRUNCATED: the file ends before its footer (the file ends mid-record); it holds 254" in out
    )
    assert "verdict: passed, walked" in out  # the verdict record precedes the summary
    code, out, _ = _cli("log", "doctor", cut)
    assert code == 1
    assert out.splitlines()[1:] == [
        "  - the file ends before its footer: it was cut short after 254 messages (up to "
        "2.490 s); `walker-sim log recover` rewrites what it holds",
    ]


def test_recover_a_killed_run_into_a_log_the_doctor_passes(killed: Path, tmp_path: Path) -> None:
    out_path = tmp_path / "recovered.mcap"
    code, out, _ = _cli("log", "recover", killed, "-o", out_path)
    assert (code, out) == (
        0,
        f"recovered 201 messages on 1 channel (2.000 s) from {killed} into {out_path}; "
        "verdict: truncated\n",
    )
    code, out, _ = _cli("log", "doctor", out_path)
    assert code == 0, out
    code, _, err = _cli("log", "recover", out_path, "-o", out_path)
    assert (code, err) == (
        2,
        f"error: {out_path}: recover writes a new file; give another output path\n",
    )


def test_recover_into_a_folder_blames_the_output_path(killed: Path, tmp_path: Path) -> None:
    folder = tmp_path / "chk"
    folder.mkdir()
    code, out, err = _cli("log", "recover", killed, "-o", folder)
    assert (code, out) == (2, "")
    assert err == f"error: {folder}: is a folder; give the name of the file to write\n"
    blocker = tmp_path / "afile"
    blocker.touch()
    code, _, err = _cli("log", "recover", killed, "-o", blocker / "x.mcap")
    assert code == 2
    assert err.startswith(f"error: {blocker}: cannot create the output folder: ")


@pytest.mark.parametrize(
    "command",
    [["info"], ["doctor"], ["recover", "-o", "x.mcap"], ["layout"]],
    ids=["info", "doctor", "recover", "layout"],
)
@pytest.mark.parametrize(
    "content", [b"hello", b"", b"\x89MCAP0\r"], ids=["text", "empty", "cut-in-magic"]
)
def test_garbage_gives_one_line_and_exit_2(
    tmp_path: Path, command: list[str], content: bytes
) -> None:
    path = tmp_path / "garbage.mcap"
    path.write_bytes(content)
    args: list[str | Path] = ["log", command[0], path, *command[1:]]
    if command[0] == "recover":
        args[-1] = tmp_path / "x.mcap"
    code, out, err = _cli(*args)
    assert (code, out) == (2, "")
    assert err == f"error: {path}: not an MCAP file (bad magic {content!r})\n"


def test_a_missing_file(tmp_path: Path) -> None:
    code, _, err = _cli("log", "info", tmp_path / "none.mcap")
    assert (code, err) == (2, f"error: {tmp_path / 'none.mcap'}: no such log file\n")


def test_magic_then_garbage_is_reported_not_raised(tmp_path: Path) -> None:
    path = tmp_path / "noise.mcap"
    path.write_bytes(b"\x89MCAP0\r\n" + bytes(range(256)) * 4)
    code, out, _ = _cli("log", "info", path)
    assert code == 0 and "TRUNCATED" in out
    code, out, _ = _cli("log", "doctor", path)
    assert code == 1
    assert out.splitlines()[1].startswith("  - the records break off after 0 messages: ")


def test_doctor_finds_a_corrupt_chunk(whole: Path, tmp_path: Path) -> None:
    data = bytearray(whole.read_bytes())
    middle = len(data) // 3  # inside the first (only) chunk's compressed records
    data[middle : middle + 16] = bytes(b ^ 0xFF for b in data[middle : middle + 16])
    bad = tmp_path / "corrupt.mcap"
    bad.write_bytes(bytes(data))
    problems = check_log(bad).problems
    assert problems[0].startswith("the records break off after ")
    assert ": CRCValidationError: crc validation failed in Chunk, expected: " in problems[0]


def _raw_log(path: Path) -> None:
    """A log a buggy writer could leave: the faults doctor must name."""
    with path.open("wb") as stream:
        writer = Writer(stream)
        writer.start()
        schema = json.dumps(object_schema(["x_m"])).encode()
        com_schema = writer.register_schema("walker_sim.com", "jsonschema", schema)
        com = writer.register_channel("/com", "json", com_schema)
        tf = writer.register_channel("/tf", "json", com_schema)
        for t_ns, body in [
            (0, b'{"x_m": 0.0}'),
            (20, b'{"x_m": NaN}'),
            (10, b'{"x_m": "far", "y_m": 1}'),
            (30, b"not json"),
        ]:
            writer.add_message(com, t_ns, body, t_ns)
        writer.add_message(tf, 0, b'{"x_m": 1.0}', 0)
        writer.add_metadata("walker_sim.run", {"scenario_name": "raw"})
        writer.finish()


def test_doctor_names_each_fault(tmp_path: Path) -> None:
    path = tmp_path / "raw.mcap"
    _raw_log(path)
    code, out, _ = _cli("log", "doctor", path)
    assert code == 1
    assert out.splitlines() == [
        f"{path}: 8 problem(s):",
        "  - /com: 1 message(s) earlier than the one before (first at 0.000 s)",
        "  - /com: 1 message(s) are not JSON objects",
        "  - /com: 1 message(s) hold NaN or Infinity (first: x_m at 0.000 s)",
        "  - /com: field 'x_m': str where the schema says number",
        "  - /com: field 'y_m': not in the schema",
        "  - /tf: schema 'walker_sim.com', expected 'foxglove.FrameTransforms'",
        "  - /tf: message encoding 'json' with a 'jsonschema' schema, expected protobuf",
        "  - no 'walker_sim.verdict' metadata record: the run did not finish",
    ]


def test_layout_is_written_beside_the_log(whole: Path) -> None:
    code, out, _ = _cli("log", "layout", whole)
    target = whole.with_suffix(".layout.json")
    assert (code, out) == (0, f"wrote {target} (Foxglove: Layouts, Import from file)\n")
    layout = json.loads(target.read_text())
    panels = layout["configById"]
    assert set(panels) == {"3D!walker", "Plot!sagittal", "Plot!lateral", "RosOut!events"}
    assert panels["RosOut!events"]["topicToRender"] == "/log"
    # No /tf in this log: the 3D panel stays in the world frame.
    assert panels["3D!walker"]["followTf"] == "world"
    # The mosaic names every panel once.
    leaves: list[str] = []

    def walk(node: object) -> None:
        if isinstance(node, str):
            leaves.append(node)
        elif isinstance(node, dict):
            walk(node["first"])
            walk(node["second"])

    walk(layout["layout"])
    assert sorted(leaves) == sorted(panels)
    code, out, _ = _cli("log", "layout", whole, "-o", whole.parent / "mine.json")
    assert (whole.parent / "mine.json").exists()


def test_layout_without_a_log_goes_to_stdout() -> None:
    code, out, _ = _cli("log", "layout")
    assert code == 0
    layout = json.loads(out)
    assert layout == load_layout()
    three_d = layout["configById"]["3D!walker"]
    assert (three_d["followTf"], three_d["followMode"]) == ("pelvis", "follow-position")
    assert three_d["topics"] == {"/scene": {"visible": True}, "/markers": {"visible": True}}


def test_layout_plots_read_fields_a_real_lipm_run_logs(tmp_path: Path) -> None:
    loaded = load_scenario(REPO / "scenarios" / "lipm" / "nominal_ecps.yaml")
    run_scenario(loaded, tmp_path / "lipm.mcap")
    fields = read_json_fields(tmp_path / "lipm.mcap")
    fitted = layout_for_log(load_layout(), set(fields), fields)
    for axis in ("sagittal", "lateral"):
        enabled = {
            s["value"] for s in fitted["configById"][f"Plot!{axis}"]["paths"] if s["enabled"]
        }
        a = "x" if axis == "sagittal" else "y"
        assert enabled == {
            f"/com.est_{a}_m",
            f"/com.ref_{a}_m",
            f"/cp.est_{a}_m",
            f"/cp.ref_{a}_m",
            f"/zmp.desired_{a}_m",
            f"/zmp.applied_{a}_m",
            f"/foxglove_script/support_edges.{a}_min_m",
            f"/foxglove_script/support_edges.{a}_max_m",
        }  # a LIPM run measures no ZMP of its own: that series is switched off
