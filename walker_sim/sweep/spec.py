"""Sweep specs: a grid of pushes over a base scenario, strict YAML with file:line errors.

A spec names a base scenario (its path taken from the spec's folder) and the grid axes; every
combination of the axes is one case, the base scenario with one push (its own pushes are dropped)::

    base: ../scenarios/walker/nominal_ecps_rigid.yaml
    grid:
      force_n: [50, 100, 150]          # push magnitude [N], horizontal
      direction_deg: [0, 90, 180, 270] # in the horizontal plane, 0 = +x (forward), 90 = +y (left)
      phase: [0.2, 0.5, 0.8]           # onset, as a fraction of the step's single support
      duration_s: [0.1]
      step: [3]                        # push step index (1-based); default: the middle step
      ground: [rigid, lawn]            # model: walker only; default: the base's ground
      controller:                      # (sagittal, lateral) law pairs; default: the base's
        - {name: ecps-ecpt, sagittal: {law: ecps}, lateral: {law: ecpt}}
        - {name: cps, sagittal: {law: cps}, lateral: {law: cps}}
        - {name: stepping-k8, sagittal: {law: ecpt}, lateral: {law: ecpt},
           step_adjustment: {enabled: true}, zmp_stiffness_per_s2: 8}  # walker only
      gait:                            # named changes to the base's gait; default: the base's
        - {name: paper}
        - {name: fast, step_period_s: 0.8, double_support_s: 0.24}
    push: {body: pelvis, point_in_body_m: [0, 0, 0]}

Only ``force_n`` is required; a missing axis takes its default (shown above). ``step``,
``ground``, ``controller`` and ``gait`` may also be empty (the base's value); an empty
``force_n``, ``direction_deg``, ``phase`` or ``duration_s`` is an error. Controller
and gait names are letters, digits and '-' ('_' separates the parts of case ids); a gait choice
changes only the gait keys it gives, and the changed gait must validate as a scenario's would.
A force of 0 is a walk without a push (an unpushed gait envelope). Unknown keys are errors;
every error names ``file:line:column`` and the key path, as scenario errors do (the YAML machinery
of :mod:`walker_sim.scenario` is reused).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, NoReturn

from pydantic import Field, ValidationError, field_validator
from ruamel.yaml.comments import CommentedMap
from ruamel.yaml.error import MarkedYAMLError, YAMLError

from walker_sim.errors import InputError, ScenarioError
from walker_sim.scenario import (
    FiniteFloat,
    GaitConfig,
    LawConfig,
    LoadedScenario,
    NonNegativeFloat,
    ShiftStiffness,
    StepAdjustmentConfig,
    StrictModel,
    Vector2,
    Vector3,
    _PlainError,
    _position,
    _to_plain,
    _yaml,
    describe_error,
    load_scenario,
    located_problems,
    model_body_names,
    unknown_body_message,
)


class SweepSpecError(InputError):
    """A sweep spec that does not validate (or whose base scenario does not)."""


CaseName = Annotated[str, Field(min_length=1, max_length=40, pattern=r"^[A-Za-z0-9\-]+$")]
Phase = Annotated[float, Field(ge=0.0, lt=1.0, allow_inf_nan=False)]
Duration = Annotated[float, Field(gt=0.0, le=60.0, allow_inf_nan=False)]
StepIndex = Annotated[int, Field(ge=1, le=200)]
GroundKind = Literal["rigid", "lawn"]

#: Name of the controller axis value when the spec keeps the base scenario's laws.
BASE_CONTROLLER = "base"
#: Name of the gait axis value when the spec keeps the base scenario's gait.
BASE_GAIT = "base"


NonEmpty = Field(min_length=1)


class ControllerChoice(StrictModel):
    """One value of the controller axis: a named (sagittal, lateral) law pair, with the base
    scenario's step adjustment and eq. (9) shift stiffness and anti-windup unless it sets its
    own."""

    name: CaseName
    """Used in case ids and file names: letters, digits and '-'."""
    sagittal: LawConfig
    lateral: LawConfig
    step_adjustment: StepAdjustmentConfig | None = None
    """Online step adjustment for this choice (model: walker); none: the base scenario's."""
    zmp_stiffness_per_s2: ShiftStiffness | None = None
    """Stiffness K of the eq. (9) CoM shift for this choice (``controller.zmp_stiffness_per_s2``
    of a scenario; model: walker); none: the base scenario's."""
    zmp_saturation_anti_windup: bool | None = None
    """The eq. (9) saturation anti-windup for this choice
    (``controller.zmp_saturation_anti_windup``; model: walker); none: the base scenario's."""


#: The eq. (9) settings a controller choice may set, as ``controller.<key>`` of its cases.
EQ9_CHOICES = (
    ("zmp_stiffness_per_s2", "the eq. (9) shift stiffness"),
    ("zmp_saturation_anti_windup", "the eq. (9) saturation anti-windup"),
)


class GaitChoice(StrictModel):
    """One value of the gait axis: a named change to the base scenario's gait (the keys of
    ``gait`` in a scenario, every one of them; the ones not given keep the base's values).
    Ranges are checked on the changed gait (:meth:`applied_to`), as GaitConfig states them."""

    name: CaseName
    """Used in case ids: letters, digits and '-'."""
    steps: int | None = None
    step_length_m: FiniteFloat | None = None
    step_width_m: FiniteFloat | None = None
    step_period_s: FiniteFloat | None = None
    double_support_s: FiniteFloat | None = None
    initial_double_support_s: FiniteFloat | None = None
    final_stand_s: FiniteFloat | None = None
    first_support: Literal["right", "left"] | None = None
    origin_xy_m: Vector2 | None = None
    swing_height_m: FiniteFloat | None = None

    def changes(self) -> dict[str, Any]:
        """The gait keys this choice sets."""
        return self.model_dump(exclude={"name"}, exclude_none=True)

    def applied_to(self, gait: GaitConfig) -> GaitConfig:
        """`gait` with this choice's changes (raises pydantic's ValidationError if invalid)."""
        return GaitConfig.model_validate(gait.model_dump() | self.changes())


class SweepGrid(StrictModel):
    """The axes; a case is one value of each. An empty step, ground, controller or gait axis
    takes the base scenario's value; the push axes must not be empty."""

    force_n: Annotated[tuple[NonNegativeFloat, ...], NonEmpty]
    """Push magnitudes [N] (horizontal)."""
    direction_deg: Annotated[tuple[FiniteFloat, ...], NonEmpty] = (0.0,)
    """Push directions [deg] in the horizontal plane: 0 = +x (forward), 90 = +y (left)."""
    phase: Annotated[tuple[Phase, ...], NonEmpty] = (0.5,)
    """Push onsets as fractions of the pushed step's single support."""
    duration_s: Annotated[tuple[Duration, ...], NonEmpty] = (0.1,)
    step: tuple[StepIndex, ...] = ()
    """Pushed steps (1-based); empty: the middle step of the base gait, (steps + 1) // 2."""
    ground: tuple[GroundKind, ...] = ()
    """Grounds (model: walker only); empty: the base scenario's."""
    controller: tuple[ControllerChoice, ...] = ()
    """Law pairs; empty: the base scenario's, named 'base'."""
    gait: tuple[GaitChoice, ...] = ()
    """Gaits; empty: the base scenario's, named 'base' (and left out of case ids)."""

    @field_validator("force_n", "direction_deg", "phase", "duration_s", "step", "ground")
    @classmethod
    def _distinct(cls, values: tuple[Any, ...]) -> tuple[Any, ...]:
        if len(set(values)) != len(values):
            dupes = sorted({v for v in values if values.count(v) > 1})
            raise ValueError(f"lists a value more than once: {dupes}")
        return values

    @field_validator("controller", "gait")
    @classmethod
    def _distinct_names(
        cls, values: tuple[ControllerChoice | GaitChoice, ...]
    ) -> tuple[ControllerChoice | GaitChoice, ...]:
        names = [c.name for c in values]
        if len(set(names)) != len(names):
            dupes = sorted({n for n in names if names.count(n) > 1})
            raise ValueError(f"names must be unique, repeated: {dupes}")
        return values


class SweepPush(StrictModel):
    """What every case's push shares."""

    body: str = "pelvis"
    point_in_body_m: Vector3 = (0.0, 0.0, 0.0)


class SweepSpec(StrictModel):
    """A push-recovery sweep."""

    base: Annotated[str, Field(min_length=1)]
    """Base scenario file, relative to the spec's folder."""
    description: str = ""
    grid: SweepGrid
    push: SweepPush = SweepPush()


@dataclass(frozen=True)
class LoadedSweep:
    """A validated spec, where it came from, and its validated base scenario."""

    spec: SweepSpec
    path: Path
    base: LoadedScenario
    base_plain: Mapping[str, Any]
    """The base scenario document as plain data (dicts, lists, scalars)."""

    @property
    def steps(self) -> tuple[int, ...]:
        if self.spec.grid.step:
            return self.spec.grid.step
        return ((self.base.scenario.gait.steps + 1) // 2,)

    @property
    def grounds(self) -> tuple[str, ...]:
        if self.base.scenario.model != "walker":
            return ("",)
        if self.spec.grid.ground:
            return self.spec.grid.ground
        return (self.base.scenario.walker.ground.kind,)

    @property
    def gaits(self) -> tuple[GaitChoice, ...]:
        return self.spec.grid.gait or (GaitChoice(name=BASE_GAIT),)

    def gait_of(self, choice: GaitChoice) -> GaitConfig:
        """The base scenario's gait with `choice`'s changes (validated at load)."""
        return choice.applied_to(self.base.scenario.gait)

    @property
    def controllers(self) -> tuple[ControllerChoice, ...]:
        if self.spec.grid.controller:
            return self.spec.grid.controller
        c = self.base.scenario.controller
        return (ControllerChoice(name=BASE_CONTROLLER, sagittal=c.sagittal, lateral=c.lateral),)


def _describe(error: Mapping[str, Any]) -> tuple[tuple[str | int, ...], str]:
    return describe_error(error, SweepSpec)


def _raise(source: str, root: Any, problems: list[tuple[tuple[str | int, ...], str]]) -> NoReturn:
    raise SweepSpecError(located_problems(source, root, problems))


def _kind(node: Any) -> str:
    if node is None:
        return "an empty document"
    if isinstance(node, list):
        return "a list"
    return f"a {type(node).__name__}"


def _without_knock_on(errors: list[Any]) -> list[Any]:
    """`errors` without a list's "too short" error when one of its items has an error: pydantic
    counts only the items that validated, so one bad item of ``[1.5]`` also made it empty."""
    item_lists = {
        tuple(e["loc"][:-1]) for e in errors if e["loc"] and isinstance(e["loc"][-1], int)
    }
    return [e for e in errors if not (e["type"] == "too_short" and tuple(e["loc"]) in item_lists)]


def parse_sweep_spec(text: str, source: str) -> tuple[SweepSpec, CommentedMap]:
    """Validate a spec document (without its base); `source` names it in errors."""
    try:
        root = _yaml().load(text)
    except MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark is not None else source
        problem = exc.problem or "invalid YAML"
        raise SweepSpecError(f"{where}: YAML syntax error: {problem}") from exc
    except YAMLError as exc:
        raise SweepSpecError(f"{source}: YAML error: {exc}") from exc
    if not isinstance(root, CommentedMap):
        raise SweepSpecError(
            f"{source}:1:1: (document): expected a mapping of sweep keys (base, grid, push), got "
            f"{_kind(root)}"
        )
    try:
        plain = _to_plain(root, ())
    except _PlainError as exc:
        _raise(source, root, [(exc.path, exc.message)])
    try:
        spec = SweepSpec.model_validate(plain)
    except ValidationError as exc:
        _raise(source, root, [_describe(error) for error in _without_knock_on(exc.errors())])
    return spec, root


def _push_body_problems(
    push: SweepPush, base: LoadedScenario
) -> list[tuple[tuple[str | int, ...], str]]:
    """The push body checked against the base's robot model (the base validated it loads)."""
    bodies = model_body_names(base.mjcf_path())
    if push.body in bodies:
        return []
    return [(("push", "body"), unknown_body_message(push.body, bodies))]


def load_sweep_spec(path: Path) -> LoadedSweep:
    """Read and validate a spec and its base scenario, and check the grid against the base."""
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise SweepSpecError(f"{path}: no such sweep spec") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise SweepSpecError(f"{path}: cannot read sweep spec: {exc}") from exc
    spec, root = parse_sweep_spec(text, source)
    base_path = Path(spec.base)
    if not base_path.is_absolute():
        base_path = path.parent / base_path
    if not base_path.is_file():
        _raise(source, root, [(("base",), f"no such scenario file {str(base_path)!r}")])
    try:
        base = load_scenario(base_path)
    except ScenarioError as exc:
        pos = _position(root, ("base",))
        where = f"{source}:{pos[0]}:{pos[1]}" if pos else source
        raise SweepSpecError(f"{where}: base: the base scenario does not validate:\n{exc}") from exc
    problems: list[tuple[tuple[str | int, ...], str]] = []
    scenario = base.scenario
    gaits: list[tuple[str, int]] = [("the base gait", scenario.gait.steps)]
    if spec.grid.gait:
        gaits = []
        for i, gait_choice in enumerate(spec.grid.gait):
            try:
                gait = gait_choice.applied_to(scenario.gait)
            except ValidationError as exc:
                for error in exc.errors():
                    key = next((p for p in error["loc"] if isinstance(p, str)), "")
                    changed = list(gait_choice.changes())
                    # A rule over several keys (double support within the period) has no key of
                    # its own: point at the first key the choice changes.
                    field = key if key in changed else (changed[0] if changed else "name")
                    _, message = _describe(error)
                    problems.append(
                        (("grid", "gait", i, field), f"the gait with this change: {message}")
                    )
                continue
            gaits.append((f"gait {gait_choice.name!r}", gait.steps))
    for i, step in enumerate(spec.grid.step):
        for what, steps in gaits:
            if step > steps:
                problems.append(
                    (
                        ("grid", "step", i),
                        f"step {step} does not exist; {what} has {steps} steps",
                    )
                )
    if scenario.model == "walker":
        problems.extend(_push_body_problems(spec.push, base))
    if scenario.model != "walker" and spec.grid.ground:
        problems.append(
            (
                ("grid", "ground"),
                f"ground applies to model: walker only, the base is model: {scenario.model}",
            )
        )
    if scenario.model != "walker":
        problems.extend(
            (("push", key), f"{key} applies to model: walker only, the base is model: lipm")
            for key in ("body", "point_in_body_m")
            if key in spec.push.model_fields_set
        )
        for i, choice in enumerate(spec.grid.controller):
            if choice.step_adjustment is not None and choice.step_adjustment.enabled:
                problems.append(
                    (
                        ("grid", "controller", i, "step_adjustment", "enabled"),
                        f"step adjustment applies to model: walker only, the base is model: "
                        f"{scenario.model}",
                    )
                )
            problems.extend(
                (
                    ("grid", "controller", i, key),
                    f"{what} applies to model: walker only, the base is model: {scenario.model}",
                )
                for key, what in EQ9_CHOICES
                if getattr(choice, key) is not None
            )
    if problems:
        _raise(source, root, problems)
    base_plain = _to_plain(_yaml().load(base.text), ())
    if "name" not in base_plain:
        base_plain["name"] = scenario.name
    return LoadedSweep(spec=spec, path=path, base=base, base_plain=base_plain)
