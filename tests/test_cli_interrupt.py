"""SIGTERM is Ctrl-C for the CLI: the log is closed with its verdict and the CLI says where."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import typer
import typer.main
from typer.testing import CliRunner

from walker_sim.cli.app import app
from walker_sim.cli.interrupts import EXIT_SIGINT, EXIT_SIGTERM, Terminated, sigterm_as_interrupt
from walker_sim.logs.reader import read_log

REPO = Path(__file__).resolve().parents[1]
WALKER = REPO / "scenarios" / "walker" / "nominal_ecpt_lawn.yaml"  # about 9 s: long enough


def _wait_for(path: Path, process: subprocess.Popen[str], timeout_s: float = 120.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not path.exists():
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, f"{path} did not appear"
        time.sleep(0.05)


def test_sigterm_closes_the_log_with_its_verdict(tmp_path: Path) -> None:
    out = tmp_path / "logs"
    log = out / "nominal_ecpt_lawn.mcap"
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    command = [sys.executable, "-c", "from walker_sim.cli import main; main()"]
    process = subprocess.Popen(
        [*command, "run", str(WALKER), "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    _wait_for(log, process)  # the recorder has opened it: the walk is under way
    process.send_signal(signal.SIGTERM)
    stdout, stderr = process.communicate(timeout=60)
    assert process.returncode == EXIT_SIGTERM, stderr
    assert stdout == ""
    assert stderr == (
        f"interrupted (SIGTERM): nominal_ecpt_lawn did not finish; its partial log is {log}\n"
    )
    summary = read_log(log)
    assert not summary.truncated
    assert summary.verdict == {"status": "interrupted", "reason": "SIGTERM"}
    assert summary.run["scenario_name"] == "nominal_ecpt_lawn"


def test_a_forked_child_still_dies_of_sigterm() -> None:
    """push-table's pool forks the CLI process; its workers must not catch SIGTERM."""
    with sigterm_as_interrupt():
        ready_r, ready_w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: sleep until killed; never return into pytest
            try:
                os.write(ready_w, b"x")
                time.sleep(30)
            finally:
                os._exit(3)
        os.read(ready_r, 1)
        os.kill(pid, signal.SIGTERM)
        _, status = os.waitpid(pid, 0)
        os.close(ready_r)
        os.close(ready_w)
    assert os.WIFSIGNALED(status) and os.WTERMSIG(status) == signal.SIGTERM


def test_sigterm_in_this_process_raises_terminated_once() -> None:
    with sigterm_as_interrupt():
        with pytest.raises(KeyboardInterrupt) as caught:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5)
        assert isinstance(caught.value, Terminated) and str(caught.value) == "SIGTERM"
        assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # a second one kills
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # restored on leaving


def test_an_interrupted_sweep_exits_143_and_says_where_its_rows_are(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def terminated(*args: object, **kwargs: object) -> None:
        raise Terminated()

    monkeypatch.setattr("walker_sim.sweep.execute.run_sweep", terminated)
    spec = REPO / "sweeps" / "lipm_push_map.yaml"
    result = CliRunner().invoke(app, ["sweep", str(spec), "--out", str(tmp_path), "--workers", "1"])
    assert result.exit_code == EXIT_SIGTERM
    assert result.stderr.endswith(
        f"interrupted (SIGTERM): finished cases are in {tmp_path / 'results.csv'}; rerun to "
        "resume\n"
    )


def _leaf_commands(command: Any, path: str = "") -> list[tuple[str, Any]]:
    """(name, command) of every leaf under typer's (own, vendored) click group `command`."""
    if hasattr(command, "commands"):
        return [
            leaf
            for name, sub in sorted(command.commands.items())
            for leaf in _leaf_commands(sub, f"{path} {name}".strip())
        ]
    return [(path, command)]


def test_every_command_ends_an_unhandled_interrupt_with_the_shell_code() -> None:
    leaves = _leaf_commands(typer.main.get_command(app))
    assert {"run", "plot", "model render", "ik demo", "push-table", "log info"} <= {
        name for name, _ in leaves
    }

    def wrapped(callback: Any) -> bool:  # typer wraps ours once more
        while callback is not None and not getattr(callback, "interruptible", False):
            callback = getattr(callback, "__wrapped__", None)
        return callback is not None

    assert [name for name, command in leaves if not wrapped(command.callback)] == []


def test_ctrl_c_in_plot_exits_130_not_aborted(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Click's own handling said "Aborted!" and exited 1."""

    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr("walker_sim.plots.figures.write_figures", interrupted)
    result = CliRunner().invoke(app, ["plot", str(tmp_path / "any.mcap")])
    assert result.exit_code == EXIT_SIGINT
    assert result.stderr == "interrupted (Ctrl-C): walker-sim plot did not finish\n"
    assert "Aborted" not in result.output


def test_sigterm_in_a_sub_command_names_it(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def terminated(*args: object, **kwargs: object) -> None:
        raise Terminated()

    monkeypatch.setattr("walker_sim.robot.render.render_keyframe", terminated)
    result = CliRunner().invoke(app, ["model", "render", "--out", str(tmp_path / "w.png")])
    assert result.exit_code == EXIT_SIGTERM
    assert result.stderr == "interrupted (SIGTERM): walker-sim model render did not finish\n"
    assert not (tmp_path / "w.png").exists()
