"""Worlds are data: walls, obstacles and named places, loaded from a JSON file.

The translator takes its place list (names and aliases) from here, so the grammar offers exactly
the places the robot can reach; the simulator takes its geometry from here.

What a command calls a place on the wire is the world's choice too (``place_values``): "name"
(the default, ``"living room"``) or "id" (``"living_room"``: each place's ``id``, or its name in
snake case), for consumers that match place ids, such as ROSGPT's TurtleBot3 parser. The grammar
is the same either way: the model writes the words people say, the converter writes the value.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from . import limits
from .errors import WorldError
from .package_data import data_path

__all__ = ["Place", "World", "load_world", "world_path", "DEFAULT_WORLD_PATH", "PLACE_VALUES"]

DEFAULT_WORLD_PATH = data_path("worlds") / "default_house.json"
PLACE_VALUES = ("name", "id")  # what a command's location value holds (see the module docstring)


@dataclass(frozen=True)
class Place:
    name: str
    x: float
    y: float
    yaw: float | None = None
    aliases: tuple[str, ...] = ()
    id: str = ""  # the wire id when the world says place_values "id"
    # what other languages call it, (lang, words) pairs: (("es", ("cocina",)), ("de", ("Küche",)))
    names: tuple[tuple[str, tuple[str, ...]], ...] = ()

    def names_in(self, langs: tuple[str, ...]) -> tuple[str, ...]:
        """What the languages ``langs`` other than English call it (English's are name and aliases)."""
        return tuple(w for lang, ws in self.names if lang in langs for w in ws)

    def __post_init__(self):
        if not self.id:
            object.__setattr__(self, "id", snake_case(self.name))


@dataclass(frozen=True)
class World:
    """A house: wall segments (x1, y1, x2, y2), obstacle polygons, named places, start place."""

    name: str
    bounds: tuple[float, float, float, float]
    walls: tuple[tuple[float, float, float, float], ...]
    obstacles: tuple[tuple[str, tuple[tuple[float, float], ...]], ...]
    places: tuple[Place, ...]
    start: str
    wall_thickness: float = 0.1
    source: str = "<memory>"
    description: str = ""
    place_values: str = "name"  # PLACE_VALUES: what go_to_goal's location value holds
    geo_origin: tuple[float, float] | None = None  # (lat, lon) of (0, 0): a drone's coordinates
    # the languages the model reads (units.LANGUAGES): the grammar offers their place words and
    # quantities (Ontology.with_languages); English alone unless a model says otherwise
    langs: tuple[str, ...] = ("en",)
    _lookup: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        for p in self.places:  # every language's words resolve: the model may copy any of them
            for key in (p.name, p.id, *p.aliases, *(w for _, ws in p.names for w in ws)):
                self._lookup[_norm(key)] = p

    def wire_value(self, place: Place) -> str:
        """What a command calls this place: its name or its id, as the world says."""
        return place.id if self.place_values == "id" else place.name

    @property
    def wire_values(self) -> list[str]:
        return [self.wire_value(p) for p in self.places]

    @property
    def place_names(self) -> list[str]:
        return [p.name for p in self.places]

    @property
    def aliases(self) -> dict[str, str]:
        """alias -> canonical place name."""
        return {a: p.name for p in self.places for a in p.aliases}

    def all_place_words(self, langs: tuple[str, ...] | None = None) -> list[str]:
        """Canonical names then aliases, then other languages' names for ``langs`` (default the
        world's ``langs``, English alone unless set): what the grammar lets the model write."""
        langs = self.langs if langs is None else langs
        words = self.place_names + list(self.aliases)
        return words + [w for p in self.places for w in p.names_in(langs) if w not in words]

    def resolve(self, name: str) -> Place:
        """Place by name, id or alias (case-, space- and underscore-insensitive); WorldError lists
        the known ones."""
        try:
            return self._lookup[_norm(name)]
        except KeyError:
            raise WorldError(
                f"unknown place {name!r} in world {self.name!r}; known places: "
                + ", ".join(self.place_names)
                + " (aliases: "
                + ", ".join(f"{a}={c}" for a, c in self.aliases.items())
                + ")"
            ) from None

    @property
    def start_place(self) -> Place:
        return self.resolve(self.start)

    def to_dict(self) -> dict:
        """Everything needed to draw the world (the web page's canvas uses this)."""
        return {
            "name": self.name,
            "description": self.description,
            "bounds": list(self.bounds),
            "wall_thickness": self.wall_thickness,
            "walls": [list(w) for w in self.walls],
            "obstacles": [{"name": n, "polygon": [list(pt) for pt in poly]} for n, poly in self.obstacles],
            "places": [
                {"name": p.name, "id": p.id, "x": p.x, "y": p.y, "yaw": p.yaw, "aliases": list(p.aliases)}
                | ({"names": {lang: list(ws) for lang, ws in p.names}} if p.names else {})
                for p in self.places
            ],
            "start": self.start,
            "place_values": self.place_values,
            **({"geo_origin": list(self.geo_origin)} if self.geo_origin else {}),
        }


def _norm(s: str) -> str:
    return " ".join(str(s).lower().replace("_", " ").split())


def snake_case(name: str) -> str:
    """ "Living Room" -> "living_room": the id form place-matching consumers use."""
    return "_".join(re.findall(r"[a-z0-9]+", name.lower()))


def _num(v, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise WorldError(f"{where}: expected a finite number, got {v!r}")
    return float(v)


def _geo(v, src: str) -> tuple[float, float] | None:
    if v is None:
        return None
    if not (isinstance(v, list) and len(v) == 2):
        raise WorldError(f"{src}: geo_origin: expected [latitude, longitude], got {v!r}")
    lat, lon = _num(v[0], f"{src}: geo_origin[0]"), _num(v[1], f"{src}: geo_origin[1]")
    if not (-90 < lat < 90 and -180 <= lon <= 180):
        raise WorldError(f"{src}: geo_origin: ({lat:g}, {lon:g}) is not a latitude and longitude")
    return lat, lon


def world_path(ref: str | Path | None) -> Path:
    """A world file: a path, or the name of a packaged world (``default_house``, ``uav_field``)."""
    if ref is None:
        return DEFAULT_WORLD_PATH
    p = Path(ref)
    packaged = data_path("worlds") / f"{p.name}.json"
    if p.suffix == "" and len(p.parts) == 1 and not p.exists() and packaged.is_file():
        return packaged
    return p


def load_world(path: str | Path | None = None) -> World:
    """Load and validate a world file, given by path or packaged name (default: the shipped house).
    Errors name file and field."""
    path = world_path(path)
    src = str(path)
    data = _read_world_json(path, src)
    place_values = _check_keys(data, src)
    bounds = _bounds(data["bounds"], src)
    walls = _walls(data["walls"], src)
    obstacles = _obstacles(data.get("obstacles", []), src)
    places = _places(data["places"], bounds, src)
    world = World(
        name=str(data["name"]),
        bounds=bounds,
        walls=tuple(walls),
        obstacles=tuple(obstacles),
        places=tuple(places),
        start=str(data["start"]),
        source=src,
        wall_thickness=_num(data.get("wall_thickness", 0.1), f"{src}: wall_thickness"),
        description=str(data.get("description", "")),
        place_values=place_values,
        geo_origin=_geo(data.get("geo_origin"), src),
    )
    try:
        world.start_place  # noqa: B018 - resolving it checks that the start place exists
    except WorldError as e:
        raise WorldError(f"{src}: start: {e}") from None
    return world


def _read_world_json(path: Path, src: str) -> dict:
    try:
        data = json.loads(limits.read_text(path, "world", WorldError))
    except FileNotFoundError:
        raise WorldError(f"{src}: world file not found") from None
    except (UnicodeDecodeError, ValueError) as e:  # JSONDecodeError, or an integer of over 4300 digits
        raise WorldError(f"{src}: not valid UTF-8 JSON ({e})") from None
    except RecursionError:
        raise WorldError(f"{src}: the JSON is nested too deeply to be a world") from None
    except OSError as e:
        raise WorldError(f"{src}: cannot read ({e})") from None
    limits.check_tree(data, src, WorldError)
    if not isinstance(data, dict):
        raise WorldError(f"{src}: top level must be an object with keys name, bounds, walls, places, start")
    return data


def _check_keys(data: dict, src: str) -> str:
    """Refuse unknown and missing top-level keys and units other than meters; return place_values."""
    required = ["name", "bounds", "walls", "places", "start"]
    optional = ["description", "units", "wall_thickness", "obstacles", "place_values", "geo_origin"]
    unknown = set(data) - set(required) - set(optional)
    if unknown:
        raise WorldError(f"{src}: unknown key(s) {sorted(unknown)}; allowed: {required} + {', '.join(optional)}")
    place_values = data.get("place_values", "name")
    if place_values not in PLACE_VALUES:
        raise WorldError(f"{src}: place_values: expected one of {list(PLACE_VALUES)}, got {place_values!r}")
    for key in required:
        if key not in data:
            raise WorldError(f"{src}: missing required key {key!r}")
    if data.get("units", "meter") != "meter":
        raise WorldError(f"{src}: units: only 'meter' is supported, got {data['units']!r}")
    return place_values


def _bounds(b, src: str) -> tuple[float, float, float, float]:
    if not (isinstance(b, list) and len(b) == 4):
        raise WorldError(f"{src}: bounds: expected [xmin, ymin, xmax, ymax], got {b!r}")
    x0, y0, x1, y1 = (_num(v, f"{src}: bounds[{i}]") for i, v in enumerate(b))
    bounds = (x0, y0, x1, y1)
    if bounds[2] <= bounds[0] or bounds[3] <= bounds[1]:
        raise WorldError(f"{src}: bounds: xmax/ymax must exceed xmin/ymin, got {b!r}")
    side = max(x1 - x0, y1 - y0)
    if side > limits.WORLD_SIDE_M:
        raise WorldError(f"{src}: bounds: {side:g} m across, over the {limits.WORLD_SIDE_M:g} m a world may be")
    return bounds


def _walls(raw, src: str) -> list[tuple[float, float, float, float]]:
    walls: list[tuple[float, float, float, float]] = []
    if not isinstance(raw, list):
        raise WorldError(f"{src}: walls: expected a list of [x1, y1, x2, y2]")
    for i, w in enumerate(raw):
        if not (isinstance(w, list) and len(w) == 4):
            raise WorldError(f"{src}: walls[{i}]: expected [x1, y1, x2, y2], got {w!r}")
        wx0, wy0, wx1, wy1 = (_num(v, f"{src}: walls[{i}][{j}]") for j, v in enumerate(w))
        walls.append((wx0, wy0, wx1, wy1))
    return walls


def _obstacles(raw, src: str) -> list[tuple[str, tuple[tuple[float, float], ...]]]:
    obstacles = []
    for i, o in enumerate(raw):
        if not (isinstance(o, dict) and isinstance(o.get("polygon"), list) and len(o["polygon"]) >= 3):
            raise WorldError(f"{src}: obstacles[{i}]: expected {{'name': str, 'polygon': [[x, y], ...≥3 points]}}")
        pts = []
        for j, pt in enumerate(o["polygon"]):
            if not (isinstance(pt, list) and len(pt) == 2):
                raise WorldError(f"{src}: obstacles[{i}].polygon[{j}]: expected [x, y], got {pt!r}")
            pts.append(
                (_num(pt[0], f"{src}: obstacles[{i}].polygon[{j}]"), _num(pt[1], f"{src}: obstacles[{i}].polygon[{j}]"))
            )
        obstacles.append((str(o.get("name", f"obstacle {i}")), tuple(pts)))
    return obstacles


def _places(raw, bounds: tuple[float, float, float, float], src: str) -> list[Place]:
    places = []
    seen: set[str] = set()
    if not isinstance(raw, list) or not raw:
        raise WorldError(f"{src}: places: expected a non-empty list of {{name, x, y, aliases?}}")
    for i, p in enumerate(raw):
        places.append(_place(i, p, bounds, seen, src))
    return places


def _place(i: int, p, bounds: tuple[float, float, float, float], seen: set[str], src: str) -> Place:
    """One place, checked; its name, aliases and id go into ``seen`` (no word may name two places)."""
    if not isinstance(p, dict) or not isinstance(p.get("name"), str) or not p["name"].strip():
        raise WorldError(f"{src}: places[{i}]: expected an object with a non-empty string 'name'")
    aliases = p.get("aliases", [])
    if not isinstance(aliases, list) or not all(isinstance(a, str) and a.strip() for a in aliases):
        raise WorldError(f"{src}: places[{i}].aliases: expected a list of non-empty strings")
    names = _names(p.get("names", {}), f"{src}: places[{i}].names")
    pid = p.get("id", snake_case(p["name"]))
    if not (isinstance(pid, str) and re.fullmatch(r"[A-Za-z0-9_]+", pid)):
        raise WorldError(f"{src}: places[{i}].id: expected letters, digits and underscores, got {pid!r}")
    for key in (p["name"], *aliases):
        if _norm(key) in seen:
            raise WorldError(f"{src}: places[{i}]: name or alias {key!r} is used twice")
        seen.add(_norm(key))
    if _norm(pid) != _norm(p["name"]):  # "living_room" is "living room" already
        if _norm(pid) in seen:
            raise WorldError(f"{src}: places[{i}].id {pid!r} is another place's name, id or alias")
        seen.add(_norm(pid))
    mine = {_norm(k) for k in (p["name"], pid, *aliases)}
    for lang, ws in names:  # one word may name this place in several languages, never two places
        for w in ws:
            if _norm(w) in seen and _norm(w) not in mine:
                raise WorldError(f"{src}: places[{i}].names.{lang}: {w!r} names another place")
            mine.add(_norm(w))
    seen |= mine
    x, y = _num(p.get("x"), f"{src}: places[{i}].x"), _num(p.get("y"), f"{src}: places[{i}].y")
    if not (bounds[0] < x < bounds[2] and bounds[1] < y < bounds[3]):
        raise WorldError(f"{src}: places[{i}] ({p['name']!r}) at ({x}, {y}) is outside bounds {list(bounds)}")
    yaw = p.get("yaw")
    yaw = None if yaw is None else _num(yaw, f"{src}: places[{i}].yaw")
    return Place(p["name"], x, y, yaw, tuple(aliases), pid, names)


def _names(raw, where: str) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """A place's ``names``: {lang: [words]}, lang a language of units.LANGUAGES other than English."""
    from .units import LANGUAGES

    if not isinstance(raw, dict):
        raise WorldError(f"{where}: expected {{language: [words]}}, got {type(raw).__name__}")
    out = []
    for lang, ws in raw.items():
        if lang not in LANGUAGES or lang == "en":
            raise WorldError(f"{where}: {lang!r} is not a language ({', '.join(x for x in LANGUAGES if x != 'en')})")
        if not isinstance(ws, list) or not ws or not all(isinstance(w, str) and w.strip() for w in ws):
            raise WorldError(f"{where}.{lang}: expected a non-empty list of non-empty strings")
        out.append((lang, tuple(ws)))
    return tuple(out)
