"""The shipped default model (SmolLM2-135M-Instruct + the LoRA adapter in models/) on the ROSGPT
paper's example commands.

Asserts what the grammar guarantees (every constrained reply is valid and executable) and what the
paper's headline example must give; accuracy over many commands is a measurement (benchmarks/)."""

import pytest

PAPER = [
    "Move 1 meter forward for two seconds.", "Rotate clockwise by 45 degrees.",
    "Turn right and move forward for 3 meters.", "Go to the kitchen and stop.",
    "Move forward for 1 meter at a speed of 0.5 meters per second.",
    "Rotate 60 degree in clockwise direction at 10 degrees per second and make pizza.",
    "Hey robot, I want you to go to the living room.", "move 10 meter away and take some picture then rotate",
    "Move 2.4 meters for 2 seconds", "Move backward 15 meters at 20 km per hour", "go to the bathroom",
    "Go straight for 3 meters, then turn right and move for 2 meters.",
    "go to the living room, rotate in place for 5 seconds, drink some water and go back home.",
    "hello my robot, would you go to the bedroom, check if there is someone and get back to the kitchen. when you reach the kitchen, rotate for 2 seconds.",
    "move backward for 2 meter then rotate 20 second unlike the earth around the sun.",
]


@pytest.fixture(scope="module")
def real():
    from rosgpt_local import Translator

    return Translator()


@pytest.mark.slow
def test_paper_commands_constrained_always_valid(real):
    from rosgpt_local.sim.executor import execute_plan

    for text in PAPER:
        r = real.translate(text)
        assert r.valid, (text, r.raw)
        real.compiled.validate_wire(r.commands)
        assert all(s.status != "rejected" for s in execute_plan(r.commands).steps)
        print(f"{r.latency_ms:6.0f} ms  {text}\n          {r.commands}")


@pytest.mark.slow
def test_default_is_the_tuned_model(real):
    assert real.backend.spec.name == "smollm2-135m-rosgpt" and real.backend.spec.adapter
    assert real.prompt == "short" and not real.few_shot


@pytest.mark.slow
def test_pizza_example_is_exactly_the_rotate(real):
    r = real.translate(PAPER[5])
    assert r.commands == [{"action": "rotate", "params": {"is_clockwise": True, "angle": 60,
                                                           "angular_velocity": 10, "unit": "degrees"}}]


@pytest.mark.slow
def test_free_mode_status_agrees_with_the_grammar(real):
    """Free replies are classified by parsing them; check that against the grammar directly."""
    from pydantic import ValidationError

    from rosgpt_local.parsing import _first_json

    for text in PAPER[:5]:
        r = real.translate(text, mode="free")
        grammatical = True
        for raw in r.raw:   # one reply per clause
            try:
                value = _first_json(raw)
                real.compiled.validate_decoded(value if isinstance(value, list) else [value])
            except (ValueError, ValidationError):
                grammatical = False
        assert (r.status == "valid") == grammatical, (text, r.raw, r.status)
