"""Friction in the motion direction x, where the balls give no elastic stiffness (paper, Sec. 4).

Models, each in its own module, behind one interface (:mod:`lmguide.friction.base`):

- :class:`StaticFriction` : Coulomb + Stribeck + viscous (no pre-sliding),
- :class:`Dahl` : Dahl (1968),
- :class:`LuGre` : Eqs. (19)-(20) of the paper (Canudas de Wit et al. 1995),
- :class:`Elastoplastic` : Dupont et al. (2002),
- :class:`MaxwellSlip` and :class:`GeneralizedMaxwellSlip` : Al-Bender, Lampaert, Swevers (2005).

:func:`simulate` integrates a carriage (default 2.50 kg, the paper's Sec. 4.1) with one of them,
driven by a force, a drive spring or a prescribed displacement (:mod:`lmguide.friction.waveforms`),
with compiled (numba) exact-per-step friction updates. :mod:`lmguide.friction.ode` gives the same
problems as ODEs for scipy's ``solve_ivp``, the independent reference. :func:`breakaway_force_levels`
gives the force levels of a virtual test as shares of a model's break-away force.
"""

from ..case.registry import FRICTION_MODELS
from .base import FrictionModel
from .dahl import Dahl
from .elastoplastic import Elastoplastic
from .gms import GeneralizedMaxwellSlip
from .levels import BREAKAWAY_SHARES, breakaway_force_levels
from .lugre import CANUDAS_1995_TABLE_I, LuGre
from .maxwell_slip import MaxwellSlip
from .simulate import Carriage, SimulationResult, simulate
from .static import StaticFriction
from .stribeck import stribeck_force
from .waveforms import Ramp, Samples, Sine

for _name, _cls in (("static", StaticFriction), ("dahl", Dahl), ("lugre", LuGre), ("elastoplastic", Elastoplastic),
                   ("maxwell-slip", MaxwellSlip), ("gms", GeneralizedMaxwellSlip)):
    FRICTION_MODELS.register(_name, _cls)

#: The models by case-file and command-line name (the registry: a model registers itself with
#: ``FRICTION_MODELS.register``).
MODELS = FRICTION_MODELS

__all__ = ["FrictionModel", "StaticFriction", "Dahl", "LuGre", "Elastoplastic", "MaxwellSlip",
           "GeneralizedMaxwellSlip", "CANUDAS_1995_TABLE_I", "Carriage", "SimulationResult", "simulate",
           "Sine", "Ramp", "Samples", "stribeck_force", "MODELS", "BREAKAWAY_SHARES", "breakaway_force_levels"]
