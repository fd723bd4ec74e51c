"""The ontology as the rest of the package reads it: frozen records built from a checked file (spec.py)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..errors import OntologyError, WorldError
from ..params import Param, Place
from ..world import World, load_world

__all__ = ["Action", "Example", "Ontology"]


@dataclass(frozen=True)
class Action:
    name: str
    description: str
    params: tuple[Param, ...]
    one_of: tuple[str, ...] = ()
    rate: dict[str, str] | None = None
    phrasing: dict = field(default_factory=dict, compare=False)

    def param(self, name: str) -> Param:
        return next(p for p in self.params if p.name == name)

    @property
    def place_params(self) -> tuple[Param, ...]:
        """Its parameters that name a place of the world (a go-to action's goal)."""
        return tuple(p for p in self.params if isinstance(p, Place))

    @property
    def wire_params(self) -> tuple[Param, ...]:
        """The parameters a wire command carries: all but the decode-only ones (``wire: none``)."""
        return tuple(p for p in self.params if p.wire != "none")


@dataclass(frozen=True)
class Example:
    text: str
    steps: tuple[dict, ...]


@dataclass(frozen=True)
class Ontology:
    name: str
    description: str
    actions: tuple[Action, ...]
    world: World
    max_steps: int
    examples: tuple[Example, ...]
    instructions: tuple[str, ...]
    source: str
    phrasing: dict = field(default_factory=dict, compare=False)
    simulator: str = "ground_robot"  # SIMULATORS: which simulated robot executes its commands

    @property
    def action_names(self) -> list[str]:
        return [a.name for a in self.actions]

    def action(self, name: str) -> Action:
        for a in self.actions:
            if a.name == name:
                return a
        raise KeyError(name)

    def with_languages(self, langs: tuple[str, ...] | list[str]) -> Ontology:
        """This ontology for a model that reads ``langs`` (``units.LANGUAGES``, English among them):
        its grammar lets the model copy those languages' quantities ("tres metros y medio", "0,5 m")
        and place words ("cocina"), and the converter reads them; the wire is unchanged."""
        import dataclasses

        from ..units import LANGUAGES

        langs = tuple(dict.fromkeys(langs))
        bad = [x for x in langs if x not in LANGUAGES]
        if bad or "en" not in langs:
            raise OntologyError(f"languages {list(langs)}: each one of {list(LANGUAGES)}, English among them")
        if langs == self.world.langs:
            return self
        return dataclasses.replace(self, world=dataclasses.replace(self.world, langs=langs))

    def with_world(self, world: World | str | Path | None = None, place_ids: bool = False) -> Ontology:
        """This ontology in another world (a world file or packaged name; None: its own), and with
        place ids on the wire where ``place_ids`` (``living_room``, as ROSGPT's TurtleBot3 parser
        reads them): no copied ontology file needed. Its examples must still name places of that
        world (``compile_ontology`` checks them)."""
        import dataclasses

        w = self.world if world is None else world if isinstance(world, World) else load_world(world)
        if place_ids:
            w = dataclasses.replace(w, place_values="id")
        if w is self.world:
            return self
        for i, ex in enumerate(self.examples):  # the examples teach the prompt: their places must exist
            for step in ex.steps:
                params = self.action(step["action"]).place_params if step.get("action") in self.action_names else ()
                for p in params:
                    try:
                        if step.get(p.key) is not None:
                            w.resolve(step[p.key])
                    except WorldError:
                        raise OntologyError(
                            f"{self.source}: examples[{i}] ({ex.text!r}) names the place {step[p.key]!r}, which "
                            f"the world {w.name!r} ({w.source}) does not have; its places: {', '.join(w.place_names)}"
                        ) from None
        return dataclasses.replace(self, world=w)
