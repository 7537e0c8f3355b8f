"""Held-out push sets: seeded random pushes through a walk, fixed footholds against stepping.

The sets of ``docs/step_adjustment.md`` ("Held-out pushes"), which no setting was chosen on: per
seed, `count` pushes (40 in the docs), each run twice, with step adjustment off (``ankle``) and on
(``stepping``). A push draws, in this order from ``numpy.random.default_rng(seed)``: the law
(CPS / CPT / eCPS / eCPT, on both axes), the ground (rigid / lawn), a force of 30-160 N in a
horizontal direction of −180° to 180° (its x and y rounded to 0.1 N), a duration of 0.1-0.5 s
(rounded to the ms), a step (2-5) and a phase of its swing (0.05-0.95, rounded to 0.001), on the
pelvis, in a 6-step walk of 0.25 m steps. These are the draws of the script behind the documented
sets of seeds 2026-2027 and 2031-2038: the same seed gives the same pushes
(``tests/test_held_out.py`` pins one of them).

A walk that fixed footholds keep and stepping loses is the set's figure of merit: "the walks that
stepping should save must not fall" (issue 8). ``stepping_options`` (the CLI's ``--stepping
KEY=VALUE``) sets fields of ``controller.step_adjustment`` in the stepping walks only, so that a
set compares an option with fixed footholds; the ankle walks keep their text, and a rerun into the
same folder reuses them. ``controller_options`` (``--controller KEY=VALUE``) set fields of
``controller`` in both walks (e.g. ``zmp_saturation_anti_windup``), so that a set compares an
option with itself on and off in another folder. The cases run through the sweep engine
(:func:`walker_sim.sweep.execute.run_cases`), so a set is resumable, runs on local processes or
Dask, and writes ``results.csv`` and ``cases/<id>.yaml`` as a sweep does.

Near a fall a walk's outcome is not monotone in the force, so a save or a loss may be an
accident of the force drawn. :meth:`HeldOutPush.scaled` (the CLI's ``--force-scale``) runs the
same push at nearby forces, and :func:`compare_scales` says which saves and losses hold at all.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pydantic
from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from walker_sim.core.capture_point import LAW_NAMES
from walker_sim.core.footsteps import GaitParams, default_footholds
from walker_sim.errors import InputError
from walker_sim.scenario import (
    ControllerConfig,
    StepAdjustmentConfig,
    describe_error,
    format_loc,
    nearest_key_hint,
)
from walker_sim.sweep.cases import SweepCase, dump_yaml, yaml_scalar

#: Drawn by index: the order is part of every set's definition (not shared with other lists).
LAWS = ("cps", "cpt", "ecps", "ecpt")
GROUNDS = ("rigid", "lawn")
MODES = ("ankle", "stepping")
FORCE_RANGE_N = (30.0, 160.0)
DURATION_RANGE_S = (0.1, 0.5)
STEP_RANGE = (2, 5)
PHASE_RANGE = (0.05, 0.95)
#: The walk every push interrupts (6 steps of 0.25 m, then a 3 s stand).
GAIT: Mapping[str, float | int] = {
    "steps": 6,
    "step_length_m": 0.25,
    "step_width_m": 0.205,
    "step_period_s": 1.2,
    "double_support_s": 0.36,
    "initial_double_support_s": 1.2,
    "final_stand_s": 3.0,
}


#: The push's direction in the walk (:attr:`HeldOutPush.direction_class`), in table order.
DIRECTION_CLASSES = (
    "forward",
    "toward the swinging foot",
    "backward",
    "toward the stance foot",
)
#: GAIT as the footstep planner's parameters.
GAIT_PARAMS = GaitParams(
    steps=int(GAIT["steps"]),
    step_length_m=float(GAIT["step_length_m"]),
    step_width_m=float(GAIT["step_width_m"]),
    step_period_s=float(GAIT["step_period_s"]),
    double_support_s=float(GAIT["double_support_s"]),
    initial_double_support_s=float(GAIT["initial_double_support_s"]),
    final_stand_s=float(GAIT["final_stand_s"]),
)
#: The foot that swings in each step of GAIT, from step 1 (step i swings the foot of foothold
#: i − 1 of the plan).
_SWING_SIDES = tuple(
    foothold.side for foothold in default_footholds(GAIT_PARAMS)[: GAIT_PARAMS.steps]
)


@dataclass(frozen=True)
class HeldOutPush:
    """One drawn push: `index` within its seed's set."""

    seed: int
    index: int
    law: str
    ground: str
    force_xy_n: tuple[float, float]
    duration_s: float
    step: int
    phase: float
    force_scale: float = 1.0
    """The drawn force times this (:meth:`scaled`); 1 for the push as drawn."""

    def scaled(self, factor: float) -> HeldOutPush:
        """The same push with its drawn force times `factor` (x and y rounded to 0.1 N, as
        drawn), to see whether an outcome holds for nearby forces."""
        if self.force_scale != 1.0:
            raise InputError(f"push {self.name} is scaled already; scale the drawn push")
        if not (math.isfinite(factor) and factor > 0.0):
            raise InputError(f"a force scale is a number > 0, got {factor}")
        fx, fy = self.force_xy_n
        force_xy_n = (round(fx * factor, 1) + 0.0, round(fy * factor, 1) + 0.0)
        return dataclasses.replace(self, force_xy_n=force_xy_n, force_scale=factor)

    @property
    def drawn_name(self) -> str:
        """The name of the push as drawn (the same at every force scale)."""
        return f"{self.seed}_h{self.index:02d}_{self.law}_{self.ground}"

    @property
    def force_n(self) -> float:
        return math.hypot(*self.force_xy_n)

    @property
    def direction_deg(self) -> float:
        return math.degrees(math.atan2(self.force_xy_n[1], self.force_xy_n[0]))

    @property
    def direction_class(self) -> str:
        """Where the push points in the walk, by 90° sectors centred on forward, on the
        swinging foot's side (the +y side in the steps that swing the left foot), backward and
        on the stance foot's side: one of :data:`DIRECTION_CLASSES`."""
        swing_side = _SWING_SIDES[self.step - 1]
        toward_swing_y = self.force_xy_n[1] if swing_side == "left" else -self.force_xy_n[1]
        angle_deg = math.degrees(math.atan2(toward_swing_y, self.force_xy_n[0]))
        if abs(angle_deg) <= 45.0:
            return DIRECTION_CLASSES[0]
        if abs(angle_deg) >= 135.0:
            return DIRECTION_CLASSES[2]
        return DIRECTION_CLASSES[1] if angle_deg > 0.0 else DIRECTION_CLASSES[3]

    @property
    def name(self) -> str:
        """:attr:`drawn_name`, with ``_x<scale>`` after it for a scaled force."""
        if self.force_scale == 1.0:
            return self.drawn_name
        return f"{self.drawn_name}_x{self.force_scale:g}"

    def describe(self) -> str:
        fx, fy = self.force_xy_n
        scale = "" if self.force_scale == 1.0 else f" ({self.force_scale:g} x the drawn force)"
        return (
            f"{LAW_NAMES[self.law]}, "
            f"{self.ground}, ({fx:g}, {fy:g}) N{scale} for {self.duration_s:g} s from "
            f"phase {self.phase:g} of step {self.step}"
        )


def draw_pushes(seed: int, count: int = 40) -> list[HeldOutPush]:
    """The first `count` pushes of the set of `seed` (a longer set starts with a shorter one)."""
    if count < 1:
        raise InputError(f"a held-out set needs at least 1 push, got count = {count}")
    if seed < 0:
        raise InputError(f"a held-out set's seed is an integer >= 0, got {seed}")
    rng = np.random.default_rng(seed)
    pushes = []
    for index in range(count):
        law = LAWS[int(rng.integers(len(LAWS)))]
        ground = GROUNDS[int(rng.integers(len(GROUNDS)))]
        force_n = float(rng.uniform(*FORCE_RANGE_N))
        angle_rad = float(rng.uniform(-math.pi, math.pi))
        duration_s = float(f"{rng.uniform(*DURATION_RANGE_S):.3f}")
        step = int(rng.integers(STEP_RANGE[0], STEP_RANGE[1] + 1))
        phase = float(f"{rng.uniform(*PHASE_RANGE):.3f}")
        force_xy_n = (
            round(force_n * math.cos(angle_rad), 1) + 0.0,
            round(force_n * math.sin(angle_rad), 1) + 0.0,
        )
        pushes.append(HeldOutPush(seed, index, law, ground, force_xy_n, duration_s, step, phase))
    return pushes


_PUSH_ID = re.compile(r"(\d+)_h(\d+)(_[a-z]+_[a-z]+)?")


def select_pushes(pushes: Sequence[HeldOutPush], ids: Sequence[str]) -> list[HeldOutPush]:
    """The pushes of `pushes` (drawn sets) named in `ids`, in the sets' order: each id is
    ``SEED_hNN`` (e.g. ``2080_h13``) or a drawn name (``2080_h13_cpt_rigid``). Raises InputError
    naming an id that is malformed, repeated, of a seed not drawn, or beyond its set's count."""
    by_key = {(p.seed, p.index): p for p in pushes}
    seeds = sorted({p.seed for p in pushes})
    wanted: set[tuple[int, int]] = set()
    for item in ids:
        match = _PUSH_ID.fullmatch(item)
        if match is None:
            raise InputError(
                f"--push {item!r}: expected SEED_hNN, e.g. 2080_h13 (push 13 of seed 2080)"
            )
        key = (int(match.group(1)), int(match.group(2)))
        if key in wanted:
            raise InputError(f"--push {item!r} names push {key[1]} of seed {key[0]} again")
        if key[0] not in seeds:
            raise InputError(f"--push {item!r}: seed {key[0]} is not among --seed {seeds}")
        push = by_key.get(key)
        if push is None:
            count = sum(1 for p in pushes if p.seed == key[0])
            raise InputError(
                f"--push {item!r}: the set of seed {key[0]} has pushes h00-h{count - 1:02d} "
                f"(--count {count})"
            )
        if match.group(3) is not None and item != push.drawn_name:
            raise InputError(
                f"--push {item!r}: push {key[1]} of seed {key[0]} is {push.drawn_name}"
            )
        wanted.add(key)
    return [p for p in pushes if (p.seed, p.index) in wanted]


def _parse_options(
    items: Sequence[str],
    flag: str,
    section: str,
    model: type[pydantic.BaseModel],
    fields: Sequence[str],
    base: Mapping[str, Any],
    example: str,
) -> dict[str, Any]:
    """``KEY=VALUE`` items of `flag` for the fields `fields` of `model` (the scenario section
    `section`), each value read as a YAML scalar and the whole checked with `base` added."""
    yaml = YAML(typ="safe")
    options: dict[str, Any] = {}
    for item in items:
        key, sep, raw = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise InputError(f"{flag} {item!r}: expected KEY=VALUE, e.g. {example}")
        if key not in fields:
            raise InputError(
                f"{flag} {item!r}: {key!r} is not a setting of {section}"
                f"{nearest_key_hint(key, fields)} (expected one of: {', '.join(fields)})"
            )
        if key in options:
            raise InputError(f"{flag} {item!r}: {key!r} is given twice")
        try:
            options[key] = yaml.load(raw) if raw.strip() else None
        except YAMLError as exc:
            raise InputError(f"{flag} {item!r}: the value is not YAML ({exc})") from None
    try:
        model.model_validate({**base, **options})
    except pydantic.ValidationError as exc:
        described = (describe_error(err, model) for err in exc.errors())
        problems = "; ".join(f"{format_loc(loc)}: {message}" for loc, message in described)
        raise InputError(f"{flag} {' '.join(items)}: {section} {problems}") from None
    return options


def parse_stepping_options(items: Sequence[str]) -> dict[str, Any]:
    """``KEY=VALUE`` settings of ``controller.step_adjustment`` for the stepping walks, each
    value read as a YAML scalar (``true``, ``0.2``, ``null``), checked against the scenario
    schema. Raises InputError naming the item, the key and what was expected."""
    fields = sorted(set(StepAdjustmentConfig.model_fields) - {"enabled"})
    return _parse_options(
        items,
        "--stepping",
        "controller.step_adjustment",
        StepAdjustmentConfig,
        fields,
        {"enabled": True},
        "tilt_clearance=true",
    )


#: Controller fields that a set fixes itself (the drawn law, and stepping per walk).
_SET_BY_THE_SET = frozenset({"sagittal", "lateral", "step_adjustment"})


def parse_controller_options(items: Sequence[str]) -> dict[str, Any]:
    """``KEY=VALUE`` settings of ``controller`` for both walks of every push (e.g.
    ``zmp_saturation_anti_windup=true``), checked as :func:`parse_stepping_options` does; the
    laws and the step adjustment are the set's own and are refused."""
    fields = sorted(set(ControllerConfig.model_fields) - _SET_BY_THE_SET)
    return _parse_options(
        items, "--controller", "controller", ControllerConfig, fields, {}, "zmp_stiffness_per_s2=8"
    )


def _format_options(options: Mapping[str, Any]) -> str:
    return ", ".join(f"{key}: {yaml_scalar(value)}" for key, value in options.items())


def _document(
    push: HeldOutPush,
    mode: str,
    case_id: str,
    stepping_options: Mapping[str, Any],
    controller_options: Mapping[str, Any],
) -> dict[str, Any]:
    if mode == "ankle":
        how = "fixed footholds"
    elif stepping_options:
        how = f"with online step adjustment ({_format_options(stepping_options)})"
    else:
        how = "with online step adjustment"
    if controller_options:
        how += f"; controller {_format_options(controller_options)}"
    step_adjustment: dict[str, Any] = {"enabled": mode == "stepping"}
    if mode == "stepping":
        step_adjustment.update(stepping_options)
    return {
        "name": case_id,
        "description": f"Held-out push {push.index} of seed {push.seed}: {push.describe()}; {how}.",
        "model": "walker",
        "seed": 7,
        "gait": dict(GAIT),
        "controller": {
            "sagittal": {"law": push.law},
            "lateral": {"law": push.law},
            "step_adjustment": step_adjustment,
            **controller_options,
        },
        "walker": {"ground": {"kind": push.ground}},
        "pushes": [
            {
                "force_n": [push.force_xy_n[0], push.force_xy_n[1], 0.0],
                "duration_s": push.duration_s,
                "start": {"step": push.step, "phase": push.phase},
                "body": "pelvis",
            }
        ],
        "expect": {"fall": False},
    }


def held_out_cases(
    pushes: Sequence[HeldOutPush],
    stepping_options: Mapping[str, Any] | None = None,
    controller_options: Mapping[str, Any] | None = None,
) -> list[SweepCase]:
    """Two cases per push (``ankle``, ``stepping``), sorted by case id; ``stepping_options``
    (from :func:`parse_stepping_options`) go into the stepping walks' step adjustment,
    ``controller_options`` (:func:`parse_controller_options`) into both walks' controller."""
    options = dict(stepping_options or {})
    controller = dict(controller_options or {})
    cases = []
    for push in pushes:
        for mode in MODES:
            case_id = f"{push.name}_{mode}"
            doc = _document(push, mode, case_id, options, controller)
            cases.append(
                SweepCase(
                    case_id=case_id,
                    controller=mode,
                    gait="base",
                    ground=push.ground,
                    step=push.step,
                    force_n=push.force_n,
                    direction_deg=push.direction_deg,
                    phase=push.phase,
                    duration_s=push.duration_s,
                    document=doc,
                    text=dump_yaml(doc),
                )
            )
    cases.sort(key=lambda c: c.case_id)
    return cases


@dataclass(frozen=True)
class SetTally:
    """Outcomes of one seed's set (or of all of them: seed None)."""

    seed: int | None
    pushes: int
    ankle_up: int
    ankle_arrived: int
    stepping_up: int
    stepping_arrived: int
    saved: tuple[str, ...]
    """Pushes that stepping keeps and fixed footholds lose."""
    lost: tuple[str, ...]
    """Pushes that fixed footholds keep and stepping loses."""
    incomplete: tuple[str, ...]
    """Pushes without both rows (a case failed, or the set was interrupted)."""


def tally(
    pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]], seed: int | None = None
) -> SetTally:
    """Count the outcomes of `pushes` (of `seed` only, if given) in the results `rows`."""
    by_id = {row["case_id"]: row for row in rows}
    mine = [p for p in pushes if seed is None or p.seed == seed]
    up = {m: 0 for m in MODES}
    arrived = {m: 0 for m in MODES}
    saved, lost, incomplete = [], [], []
    for push in mine:
        ankle = by_id.get(f"{push.name}_ankle")
        stepping = by_id.get(f"{push.name}_stepping")
        if ankle is None or stepping is None:
            incomplete.append(push.name)
            continue
        for mode, row in (("ankle", ankle), ("stepping", stepping)):
            up[mode] += row["fell"] == "false"
            arrived[mode] += row["arrived"] == "true"
        if ankle["fell"] == "true" and stepping["fell"] == "false":
            saved.append(push.name)
        if ankle["fell"] == "false" and stepping["fell"] == "true":
            lost.append(push.name)
    return SetTally(
        seed=seed,
        pushes=len(mine),
        ankle_up=up["ankle"],
        ankle_arrived=arrived["ankle"],
        stepping_up=up["stepping"],
        stepping_arrived=arrived["stepping"],
        saved=tuple(saved),
        lost=tuple(lost),
        incomplete=tuple(incomplete),
    )


def _tally_row(label: str, t: SetTally) -> str:
    """A table row: pushes with both results, walks up (of them, arrive), saves, losses."""
    return (
        f"| {label} | {t.pushes - len(t.incomplete)} | "
        f"{t.ankle_up} ({t.ankle_arrived}) | {t.stepping_up} ({t.stepping_arrived}) | "
        f"{len(t.saved)} | {len(t.lost)} |"
    )


def _breakdown_table(pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]]) -> list[str]:
    """All seeds together, by law, by ground and by the push's direction in the walk (the
    classes that were drawn)."""
    lines = [
        "| law, ground or push direction | pushes | fixed footholds: up (arrive) "
        "| stepping: up (arrive) | saved | lost |",
        "|---|---|---|---|---|---|",
    ]
    groups = [(LAW_NAMES[law], [p for p in pushes if p.law == law]) for law in LAWS]
    groups += [(ground, [p for p in pushes if p.ground == ground]) for ground in GROUNDS]
    groups += [
        (direction, [p for p in pushes if p.direction_class == direction])
        for direction in DIRECTION_CLASSES
    ]
    for label, mine in groups:
        if not mine:
            continue
        lines.append(_tally_row(label, tally(mine, rows)))
    return lines


@dataclass(frozen=True)
class ScaleComparison:
    """Each drawn push over several force scales (:meth:`HeldOutPush.scaled`): whether stepping's
    save or loss at the drawn force holds at the nearby ones. Outcomes near a fall are not
    monotone in the force, so one walk's save or loss can be an accident of its exact force.
    Names are :attr:`HeldOutPush.drawn_name`; only pushes with both rows at every scale count."""

    scales: tuple[float, ...]
    pushes: int
    saved_at_every_scale: tuple[str, ...]
    lost_at_every_scale: tuple[str, ...]
    stepping_up_at_more_scales: tuple[str, ...]
    """Pushes whose stepping walk stays up at more of the scales than its fixed-foothold walk."""
    stepping_up_at_fewer_scales: tuple[str, ...]
    outcomes: Mapping[str, tuple[str, str]]
    """Per push, a letter per scale for the fixed-foothold and the stepping walk: ``A`` up and
    arrived, ``u`` up, ``F`` fell (e.g. ``("AAAAA", "AAAuF")``)."""


def _outcome_letter(row: Mapping[str, str]) -> str:
    if row["fell"] != "false":
        return "F"
    return "A" if row["arrived"] == "true" else "u"


def compare_scales(
    pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]]
) -> ScaleComparison:
    """:class:`ScaleComparison` of `pushes` (every drawn push at each of its scales) in `rows`."""
    by_id = {row["case_id"]: row for row in rows}
    scales = tuple(sorted({p.force_scale for p in pushes}))
    by_drawn: dict[str, dict[float, HeldOutPush]] = {}
    for push in pushes:
        by_drawn.setdefault(push.drawn_name, {})[push.force_scale] = push
    complete = 0
    saved, lost, more, fewer = [], [], [], []
    outcomes: dict[str, tuple[str, str]] = {}
    for drawn, at_scale in by_drawn.items():
        letters = {mode: "" for mode in MODES}
        for scale in scales:
            for mode in MODES:
                at = at_scale.get(scale)
                row = by_id.get(f"{at.name}_{mode}") if at is not None else None
                if row is not None:
                    letters[mode] += _outcome_letter(row)
        if len(letters["ankle"]) == len(letters["stepping"]) == len(scales):
            complete += 1
            outcomes[drawn] = (letters["ankle"], letters["stepping"])
            ankle = [letter != "F" for letter in letters["ankle"]]
            stepping = [letter != "F" for letter in letters["stepping"]]
            if all(s and not a for a, s in zip(ankle, stepping, strict=True)):
                saved.append(drawn)
            if all(a and not s for a, s in zip(ankle, stepping, strict=True)):
                lost.append(drawn)
            if sum(stepping) > sum(ankle):
                more.append(drawn)
            if sum(stepping) < sum(ankle):
                fewer.append(drawn)
    return ScaleComparison(
        scales=scales,
        pushes=complete,
        saved_at_every_scale=tuple(saved),
        lost_at_every_scale=tuple(lost),
        stepping_up_at_more_scales=tuple(more),
        stepping_up_at_fewer_scales=tuple(fewer),
        outcomes=outcomes,
    )


def _scale_label(scale: float) -> str:
    return "the drawn forces" if scale == 1.0 else f"{scale:g} x the drawn forces"


def _scales_section(pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]]) -> list[str]:
    c = compare_scales(pushes, rows)
    lines = [
        "",
        "By force scale (every drawn push at each scale):",
        "",
        "| force scale | pushes | fixed footholds: up (arrive) | stepping: up (arrive) "
        "| saved | lost |",
        "|---|---|---|---|---|---|",
    ]
    for scale in c.scales:
        lines.append(
            _tally_row(f"{scale:g}", tally([p for p in pushes if p.force_scale == scale], rows))
        )
    listed = ", ".join(f"{s:g}" for s in c.scales)
    lines += [
        "",
        f"Over the scales {listed}, of {c.pushes} drawn pushes with every walk run: "
        f"saved at every scale {len(c.saved_at_every_scale)}, lost at every scale "
        f"{len(c.lost_at_every_scale)}; stepping stays up at more scales than fixed footholds "
        f"in {len(c.stepping_up_at_more_scales)}, at fewer in "
        f"{len(c.stepping_up_at_fewer_scales)}.",
    ]
    for title, names in (
        ("Lost at every scale", c.lost_at_every_scale),
        ("Stepping up at fewer scales than fixed footholds", c.stepping_up_at_fewer_scales),
    ):
        if names:
            lines += ["", f"{title} (at {listed}; A up and arrived, u up, F fell):", ""]
            lines += [
                f"- {name}: fixed footholds {c.outcomes[name][0]}, stepping {c.outcomes[name][1]}"
                for name in names
            ]
    return lines


def summary_markdown(pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]]) -> str:
    """A table per seed and in all, and one by law, by ground and by push direction: walks
    that stay up (of them, arrive), saves and losses. With pushes at several force scales,
    those tables are of the drawn forces (or of the lowest scale, if 1 is not among them),
    followed by a table per scale and :func:`compare_scales`."""
    scales = sorted({p.force_scale for p in pushes})
    if len(scales) > 1:
        main = 1.0 if 1.0 in scales else scales[0]
        lines = [f"At {_scale_label(main)}:", ""]
        lines += _main_tables([p for p in pushes if p.force_scale == main], rows)
        lines += _scales_section(pushes, rows)
    else:
        lines = _main_tables(pushes, rows)
    return "\n".join(lines) + "\n"


def _main_tables(pushes: Sequence[HeldOutPush], rows: Sequence[Mapping[str, str]]) -> list[str]:
    seeds = sorted({p.seed for p in pushes})
    tallies = [tally(pushes, rows, s) for s in seeds]
    if len(seeds) > 1:
        tallies.append(tally(pushes, rows))
    lines = [
        "| seed | pushes | fixed footholds: up (arrive) | stepping: up (arrive) | saved | lost |",
        "|---|---|---|---|---|---|",
    ]
    lines += [_tally_row("all" if t.seed is None else str(t.seed), t) for t in tallies]
    lines += ["", *_breakdown_table(pushes, rows)]
    everything = tallies[-1]
    by_name = {p.name: p for p in pushes}
    if everything.saved:
        lines += ["", "Lost with fixed footholds, kept with stepping:", ""]
        lines += [f"- {name}: {by_name[name].describe()}" for name in everything.saved]
    if everything.lost:
        lines += ["", "Kept by fixed footholds, lost with stepping:", ""]
        lines += [f"- {name}: {by_name[name].describe()}" for name in everything.lost]
    if everything.incomplete:
        lines += ["", f"Without both results ({len(everything.incomplete)}): rerun to retry."]
        lines += [f"- {name}" for name in everything.incomplete]
    return lines
