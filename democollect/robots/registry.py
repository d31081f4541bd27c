"""The robot backends a recipe can name: each registers its settings model and its factory.

    register_backend("sim_panda", SimPandaSettings, make_sim_panda, simulated=True)

A registration module must be cheap to import (recipes.py validates `robot:` against the
registered settings models): the vendor libraries (pybullet, FrankaPy) are imported inside
the factory. The built-in backends register in `robots/settings_<name>.py`, loaded on the
first question to the registry; adding one is one module (its settings model, a factory
and the `register_backend` call) and its name in `_BUILTIN`.

`simulated` backends are built by the sim workcell (democollect.sim), which owns the
pybullet world and hands the factory its client; `rig.make_rig` builds every other backend
with `make_backend(recipe)`.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, get_args

from democollect.errors import DemocollectError
from democollect.robots.base import Hand, RobotBackend
from democollect.robots.settings import HandSpec, RobotSettings

# Modules that register a built-in backend or hand when imported (all inside democollect.robots).
_BUILTIN = ("democollect.robots.settings_sim_panda", "democollect.robots.settings_frankapy",
            "democollect.robots.settings_pi_hand")

BackendFactory = Callable[..., RobotBackend]


class UnknownBackend(DemocollectError, ValueError):
    """A backend name nothing registered; the message lists the registered ones."""


@dataclass(frozen=True)
class BackendEntry:
    """One registered backend."""

    name: str
    settings_model: type[RobotSettings]
    factory: BackendFactory  # factory(settings, **context) -> RobotBackend
    simulated: bool = False


_BACKENDS: dict[str, BackendEntry] = {}
_HANDS: dict[str, tuple[type[HandSpec], Callable[..., Hand]]] = {}
_loaded = False


def register_backend(name: str, settings_model: type[RobotSettings], factory: BackendFactory,
                     *, simulated: bool = False) -> BackendEntry:
    """Register a backend under `name`; its settings model's `backend` must be `Literal[name]`.

    Registering the same model again is a no-op; another model under a taken name is a ValueError.
    """
    if not (isinstance(settings_model, type) and issubclass(settings_model, RobotSettings)):
        raise TypeError(f"backend {name!r}: the settings model must subclass RobotSettings, got {settings_model!r}")
    field = settings_model.model_fields.get("backend")
    if field is None or get_args(field.annotation) != (name,):
        raise ValueError(f"backend {name!r}: {settings_model.__name__}.backend must be Literal[{name!r}]")
    if not settings_model.JOINTS:
        raise ValueError(f"backend {name!r}: {settings_model.__name__}.JOINTS names no joint")
    entry = BackendEntry(name, settings_model, factory, simulated)
    old = _BACKENDS.get(name)
    if old is not None and old.settings_model is not settings_model:
        raise ValueError(f"backend {name!r} is already registered (by {old.settings_model.__name__})")
    _BACKENDS[name] = entry
    return entry


def unregister_backend(name: str) -> None:
    """Forget a registered backend (for tests and plugins that registered one themselves)."""
    _BACKENDS.pop(name, None)


def _load_builtin() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        for module in _BUILTIN:
            importlib.import_module(module)


def backend_names() -> list[str]:
    """The registered backend names, sorted."""
    _load_builtin()
    return sorted(_BACKENDS)


def backend_settings_models() -> tuple[type[RobotSettings], ...]:
    """The settings model of every registered backend (by name): the union recipes validate against."""
    _load_builtin()
    return tuple(_BACKENDS[n].settings_model for n in sorted(_BACKENDS))


def backend_entry(name: str) -> BackendEntry:
    """The registration of backend `name`; UnknownBackend listing the registered ones."""
    _load_builtin()
    try:
        return _BACKENDS[name]
    except KeyError:
        raise UnknownBackend(f"unknown robot backend {name!r} (registered: {', '.join(backend_names())})") from None


def make_backend(recipe: Any, **context: Any) -> RobotBackend:
    """Build the backend a recipe (or its `robot` settings) names: its factory(settings, **context).

    The vendor library is imported now; without it the factory raises BackendUnavailable.
    """
    settings = recipe if isinstance(recipe, RobotSettings) else recipe.robot
    return backend_entry(settings.backend).factory(settings, **context)


# --- five-finger hands (a recipe's `hand:` section) ----------------------------------


def register_hand(kind: str, settings_model: type[HandSpec], factory: Callable[..., Hand]) -> None:
    """Register a hand `kind`: its settings model (`kind: Literal[kind]`) and factory(settings) -> Hand."""
    if not (isinstance(settings_model, type) and issubclass(settings_model, HandSpec)):
        raise TypeError(f"hand {kind!r}: the settings model must subclass HandSpec, got {settings_model!r}")
    field = settings_model.model_fields.get("kind")
    if field is None or get_args(field.annotation) != (kind,):
        raise ValueError(f"hand {kind!r}: {settings_model.__name__}.kind must be Literal[{kind!r}]")
    old = _HANDS.get(kind)
    if old is not None and old[0] is not settings_model:
        raise ValueError(f"hand {kind!r} is already registered (by {old[0].__name__})")
    _HANDS[kind] = (settings_model, factory)


def hand_kinds() -> list[str]:
    """The registered hand kinds, sorted."""
    _load_builtin()
    return sorted(_HANDS)


def hand_settings_models() -> tuple[type[HandSpec], ...]:
    """The settings model of every registered hand kind (what a recipe's `hand:` validates against)."""
    _load_builtin()
    return tuple(_HANDS[k][0] for k in sorted(_HANDS))


def make_hand(spec: HandSpec, **context: Any) -> Hand:
    """Build the hand a recipe's `hand:` section describes."""
    _load_builtin()
    try:
        _model, factory = _HANDS[spec.kind]
    except KeyError:
        raise UnknownBackend(f"unknown hand kind {spec.kind!r} (registered: {', '.join(hand_kinds())})") from None
    return factory(spec, **context)
