"""A step is taken for landed only where its foot is on the ground (step adjustment).

The ankle F/T sensor measures the wrench of the ankle on the foot, so it also reads the foot's own
weight and inertia. A swing re-planned by a prediction comes straight down in its last 0.05 s;
accelerated down that hard, a foot read 30-60 N in the air, with no contact in MuJoCo, and the
step adjuster took it for landed there. These runs check that against the simulator's contacts.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from walker_sim.control.scenario_run import WalkerRun, prepare_walker_run
from walker_sim.scenario import LoadedScenario, load_scenario, parse_scenario

ROOT = Path(__file__).resolve().parents[1]
WALK = ROOT / "scenarios" / "push_recovery" / "random_cpt_rigid_stepping.yaml"


def _with_contact_height(text: str, value: str) -> str:
    old = "step_adjustment: {enabled: true}"
    assert old in text
    return text.replace(old, f"step_adjustment: {{enabled: true, contact_height_m: {value}}}")


def _landings_in_the_air(run: WalkerRun) -> tuple[list[float], int, list[float]]:
    """Run the walk; return the times of 'landed' re-plans made while that foot had no contact
    with the floor in MuJoCo, how many 'landed' re-plans there were, and the times of the run's
    own ``landed_in_the_air`` warnings."""
    controller, data = run.controller, run.data
    adjuster = controller.step_adjuster
    assert adjuster is not None
    foot_geoms = run.scene.foot_geom_ids
    floor = run.scene.floor_geom_id
    seen = 0
    in_air: list[float] = []
    tick = controller.tick

    def on_floor(foot: int) -> bool:
        for i in range(data.ncon):
            contact = data.contact[i]
            pair = {int(contact.geom1), int(contact.geom2)}
            if pair == {foot_geoms[foot], floor}:
                return True
        return False

    def traced(time_s: float, est: object) -> np.ndarray:
        nonlocal seen
        out = tick(time_s, est)  # type: ignore[arg-type]
        for adjustment in adjuster.adjustments[seen:]:
            if adjustment.kind == "landed":
                hold = controller.plan.footholds[adjustment.step_index + 1]
                foot = 0 if hold.side == "left" else 1
                if not on_floor(foot):
                    in_air.append(round(time_s, 3))
        seen = len(adjuster.adjustments)
        return out

    controller.tick = traced  # type: ignore[method-assign]
    outcome = run.run(None)
    landed = sum(a.kind == "landed" for a in adjuster.adjustments)
    warned = [
        float(event.split(" s ", 1)[0])
        for event in outcome.events
        if event.split(" s ", 1)[1].startswith("landed_in_the_air:")
    ]
    return in_air, landed, warned


@pytest.mark.slow
def test_a_foot_read_loaded_in_the_air_is_taken_for_landed_on_the_force_alone() -> None:
    """The fault that ``contact_height_m`` removes, shown on the walk where it was traced."""
    run = prepare_walker_run(load_scenario(WALK))
    in_air, _, warned = _landings_in_the_air(run)
    assert 4.765 in in_air
    # The run warns of each such landing in its log, and of no other.
    assert warned == in_air


@pytest.mark.slow
def test_with_contact_height_every_landing_is_made_on_the_ground() -> None:
    text = _with_contact_height(WALK.read_text(encoding="utf-8"), "0.02")
    scenario = parse_scenario(text, "contact_height.yaml", "contact_height")
    run = prepare_walker_run(LoadedScenario(scenario, WALK, text))
    in_air, landed, warned = _landings_in_the_air(run)
    assert landed >= 1
    assert in_air == []
    assert warned == []
