"""Property tests, seeded (hypothesis derandomised): for any plan the executor never commands a
twist above the robot's limits, always ends with a zero twist, never reaches a non-finite pose and
stays within its simulated-time budget; for any Unicode text the translator returns a valid
command list or one clean InputError."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosgpt_local import InputError, load_world
from rosgpt_local.errors import PlanError
from rosgpt_local.sim import executor
from rosgpt_local.sim.robot import RobotSpec

WORLD = load_world()
SPEC = RobotSpec()
BUDGET = 90.0

numbers = st.one_of(st.none(), st.booleans(), st.integers(-10, 5000),
                    st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6),
                    st.sampled_from([0, 0.001, 0.5, 1, 30, 90, 360, 600, 3600, 1e5]), st.text(max_size=3))
place = st.one_of(st.sampled_from(WORLD.all_place_words() + ["garage", "living_room", ""]), st.integers(), st.none())
command = st.one_of(
    st.fixed_dictionaries({"action": st.just("move"), "params": st.fixed_dictionaries(
        {"is_forward": st.one_of(st.booleans(), st.none())},
        optional={"distance": numbers, "duration": numbers, "linear_speed": numbers, "unit": st.sampled_from(["meter", "feet"])})}),
    st.fixed_dictionaries({"action": st.just("rotate"), "params": st.fixed_dictionaries(
        {"is_clockwise": st.booleans()},
        optional={"angle": numbers, "duration": numbers, "angular_velocity": numbers, "unit": st.just("degrees")})}),
    st.fixed_dictionaries({"action": st.just("go_to_goal"), "params": st.fixed_dictionaries(
        {"location": st.one_of(st.fixed_dictionaries({"type": st.just("str"), "value": place}), place)})}),
    st.dictionaries(st.text(max_size=8), st.one_of(st.none(), st.integers(), st.text(max_size=5)), max_size=3),
)


class Recording(executor.SimRun):
    """The simulator's own run, recording every twist it is told to send (not just the samples)."""

    def __init__(self, *a):
        super().__init__(*a)
        self.sent: list[tuple[float, float]] = []

    def tick(self, v, w):
        self.sent.append((v, w))
        super().tick(v, w)


@settings(max_examples=1500, deadline=None, derandomize=True)
@given(plan=st.lists(command, max_size=6))
def test_any_plan_is_safe(plan):
    run = Recording(WORLD, SPEC, None)
    try:
        steps, _, final = executor.execute_on(run, plan, WORLD, BUDGET)
    except PlanError:
        return   # refused as a whole (e.g. not a list of objects), nothing moved
    assert all(abs(v) <= SPEC.max_linear + 1e-9 and abs(w) <= SPEC.max_angular + 1e-9 for v, w in run.sent)
    if run.sent:
        assert run.sent[-1] == (0.0, 0.0) or run.robot.stopped   # settle() brakes with zero twists
        assert run.robot.v == 0.0 and run.robot.w == 0.0
    assert all(math.isfinite(c) for c in final) and all(math.isfinite(c) for p in run.trajectory for c in p[1:4])
    assert run.robot.time <= BUDGET + 5.0                         # the budget, plus the last settle
    assert {s.status for s in steps} <= {"done", "blocked", "timeout", "rejected", "skipped"}


unicode_texts = st.text(alphabet=st.characters(codec="utf-8"), min_size=0, max_size=80)


@settings(max_examples=600, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=unicode_texts)
def test_any_text_is_a_valid_command_list_or_a_clean_error(tiny_translator, text):
    try:
        r = tiny_translator.translate(text)
    except InputError as e:
        assert str(e) and ("empty" in str(e) or "limit" in str(e) or "surrogate" in str(e)), e
        return
    assert r.valid and isinstance(r.commands, list)
    tiny_translator.compiled.validate_wire(r.commands)


@pytest.mark.parametrize("text", ["turn left \ud800", "\udfff", "go " * 400])
def test_bad_unicode_and_long_texts_are_input_errors(tiny_translator, text):
    with pytest.raises(InputError):
        tiny_translator.translate(text)
