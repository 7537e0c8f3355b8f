"""The cases of a sweep: one per grid point, each a complete scenario document.

A case's id is built from its grid values, so it stays the same when other axes grow or the grid
is reordered; the id is also the case scenario's name and its file name (``cases/<id>.yaml``).
The scenario text is emitted by a small deterministic YAML writer (the same case always gives
the same bytes). Resumed results are keyed by :attr:`SweepCase.resume_sha256`, the SHA-256 of
that text without ``name`` and ``description`` (which do not change the simulation; the
description names the spec file): a changed base scenario reruns its cases, a copied or renamed
spec does not.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from walker_sim.scenario import Scenario, validation_input
from walker_sim.sweep.spec import EQ9_CHOICES, LoadedSweep, SweepSpecError


def _num(value: float) -> str:
    """Short, exact enough and id-safe: 10 significant digits, no trailing zeros."""
    return format(value, ".10g")


@dataclass(frozen=True)
class SweepCase:
    """One grid point and its scenario."""

    case_id: str
    controller: str
    gait: str
    """The gait choice's name ('base' without a gait axis)."""
    ground: str
    """'' for LIPM bases (no ground)."""
    step: int
    force_n: float
    direction_deg: float
    phase: float
    duration_s: float
    document: Mapping[str, Any]
    """The case scenario as plain data."""
    text: str
    """``document`` as YAML: what ``cases/<id>.yaml`` holds."""

    @property
    def impulse_n_s(self) -> float:
        """|F| duration [N s]."""
        return self.force_n * self.duration_s

    @property
    def resume_sha256(self) -> str:
        """What keys a resumed row: the hash of the case scenario without its name and
        description, i.e. of what the simulation reads (the case id keys the name)."""
        return hashlib.sha256(resume_text(self.document).encode("utf-8")).hexdigest()[:16]

    def scenario(self) -> Scenario:
        return Scenario.model_validate(validation_input(self.document))


#: Scenario keys that label a case without changing its simulation.
LABEL_KEYS = ("name", "description")


def resume_text(document: Mapping[str, Any]) -> str:
    """`document` as YAML without its :data:`LABEL_KEYS`: what the resume key hashes."""
    return dump_yaml({k: v for k, v in document.items() if k not in LABEL_KEYS})


def push_force_n(force_n: float, direction_deg: float) -> list[float]:
    """World-frame force [N] of magnitude `force_n` at `direction_deg` in the horizontal plane."""
    angle = math.radians(direction_deg)
    # Rounded to the nN so that e.g. 90 deg gives an exact zero in x (no -0.0 either).
    return [
        round(force_n * math.cos(angle), 9) + 0.0,
        round(force_n * math.sin(angle), 9) + 0.0,
        0.0,
    ]


def expand_cases(sweep: LoadedSweep) -> list[SweepCase]:
    """Every combination of the grid axes, sorted by case id."""
    grid = sweep.spec.grid
    base = sweep.base
    model = base.scenario.model
    base_doc = copy.deepcopy(dict(sweep.base_plain))
    # The cases are written elsewhere: a relative robot file must stay the base's.
    walker = base_doc.get("walker")
    if isinstance(walker, dict) and walker.get("mjcf") and base.path is not None:
        mjcf = base.path.parent / str(walker["mjcf"])
        walker["mjcf"] = str(mjcf.resolve())
    base_doc.pop("pushes", None)
    cases: list[SweepCase] = []
    with_gait_axis = bool(grid.gait)
    axes = itertools.product(
        sweep.controllers,
        sweep.gaits,
        sweep.grounds,
        sweep.steps,
        grid.force_n,
        grid.direction_deg,
        grid.phase,
        grid.duration_s,
    )
    for controller, gait, ground, step, force, direction, phase, duration in axes:
        parts = [controller.name] + ([gait.name] if with_gait_axis else [])
        parts += [ground] if ground else []
        parts += [f"s{step}", f"f{_num(force)}", f"d{_num(direction)}"]
        parts += [f"p{_num(phase)}", f"t{_num(duration)}"]
        case_id = "_".join(parts)
        doc: dict[str, Any] = {"name": case_id, "description": ""}
        doc.update(copy.deepcopy(base_doc))
        doc["name"] = case_id
        gait_text = f", gait {gait.name}" if with_gait_axis else ""
        doc["description"] = (
            f"Sweep case {case_id} of {sweep.path.name}: {_num(force)} N at {_num(direction)} deg "
            f"for {_num(duration)} s from phase {_num(phase)} of step {step}{gait_text}. "
            f"Base: {base.scenario.name}."
        )
        if gait.changes():
            doc["gait"] = {**doc.get("gait", {}), **gait.changes()}
        doc.setdefault("controller", {})
        doc["controller"]["sagittal"] = controller.sagittal.model_dump(exclude_defaults=True)
        doc["controller"]["lateral"] = controller.lateral.model_dump(exclude_defaults=True)
        if controller.step_adjustment is not None:
            doc["controller"]["step_adjustment"] = controller.step_adjustment.model_dump()
        for key, _ in EQ9_CHOICES:
            if getattr(controller, key) is not None:
                doc["controller"][key] = getattr(controller, key)
        if model == "walker":
            doc.setdefault("walker", {}).setdefault("ground", {})["kind"] = ground
        push: dict[str, Any] = {
            "force_n": push_force_n(force, direction),
            "duration_s": duration,
            "start": {"step": step, "phase": phase},
        }
        if model == "walker":  # a LIPM push acts on the point mass
            push["body"] = sweep.spec.push.body
            push["point_in_body_m"] = list(sweep.spec.push.point_in_body_m)
        doc["pushes"] = [push]
        # The outcome is the table's; the case expects only to stay up.
        doc["expect"] = {"fall": False}
        cases.append(
            SweepCase(
                case_id=case_id,
                controller=controller.name,
                gait=gait.name,
                ground=ground,
                step=step,
                force_n=force,
                direction_deg=direction,
                phase=phase,
                duration_s=duration,
                document=doc,
                text=dump_yaml(doc),
            )
        )
    cases.sort(key=lambda c: c.case_id)
    ids = [c.case_id for c in cases]
    if len(set(ids)) != len(ids):
        dupes = sorted({i for i in ids if ids.count(i) > 1})[:5]
        raise SweepSpecError(
            f"{sweep.path}: grid values that print alike give the same case id: {dupes}"
        )
    try:
        for case in cases[:1]:
            case.scenario()
    except ValueError as exc:
        raise SweepSpecError(
            f"{sweep.path}: the cases do not validate as scenarios: {exc}"
        ) from exc
    return cases


# -------------------------------------------------------------------------------------------
# A deterministic YAML writer for plain data (block mappings, flow lists of scalars)


def yaml_scalar(value: Any) -> str:
    """One scalar as :func:`dump_yaml` writes it (``null``, ``true``, ``0.2``, ``"text"``)."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"cannot write the non-finite number {value!r}")
        text = repr(value)
        # YAML 1.2 floats need a dot or an exponent to stay floats ("1e16" is fine, "1" is not).
        return text if any(c in text for c in ".eE") else text + ".0"
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)
    raise ValueError(f"cannot write {type(value).__name__} to YAML")


def _is_scalar(value: Any) -> bool:
    return not isinstance(value, dict | list | tuple)


def _emit(value: Any, indent: int, out: list[str]) -> None:
    pad = " " * indent
    if isinstance(value, dict):
        for key, item in value.items():
            if isinstance(item, dict) and item:
                out.append(f"{pad}{key}:")
                _emit(item, indent + 2, out)
            elif isinstance(item, list | tuple) and item and not all(map(_is_scalar, item)):
                out.append(f"{pad}{key}:")
                _emit(item, indent + 2, out)
            else:
                out.append(f"{pad}{key}: {_inline(item)}")
        return
    for item in value:
        if isinstance(item, dict) and item:
            lines: list[str] = []
            _emit(item, indent + 2, lines)
            lines[0] = f"{pad}- " + lines[0][indent + 2 :]
            out.extend(lines)
        else:
            out.append(f"{pad}- {_inline(item)}")


def _inline(value: Any) -> str:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_inline(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_inline(v) for v in value) + "]"
    return yaml_scalar(value)


def dump_yaml(document: Mapping[str, Any]) -> str:
    """`document` (plain dicts, lists and scalars) as block YAML, deterministically."""
    out: list[str] = []
    _emit(dict(document), 0, out)
    return "\n".join(out) + "\n"
