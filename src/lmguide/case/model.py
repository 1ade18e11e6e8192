"""The case: a guide, its preload, its rigid body and its load, as frozen dataclasses (SI units).

Coordinates: origin at the mass centre of block + payload, x the motion direction, y lateral,
z vertical (up). A case built from a file has already been shifted to that origin.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, Mapping

import numpy as np

__all__ = ["Material", "Row", "Preload", "RigidBody", "ExternalLoad", "Case", "STEEL"]


@dataclass(frozen=True)
class Material:
    """An isotropic elastic material.

    Attributes
    ----------
    name : label
    youngs_modulus : E [Pa]
    poisson_ratio : nu [-]
    density : rho [kg/m^3]
    """

    name: str
    youngs_modulus: float
    poisson_ratio: float
    density: float


#: Bearing steel, typical values (assumed: 206 GPa, 0.3, 7850 kg/m^3; e.g. JIS SUJ2 / AISI 52100).
STEEL = Material("steel", 206e9, 0.3, 7850.0)


@dataclass(frozen=True)
class Row:
    """One row of loaded balls.

    Attributes
    ----------
    name : label of the row
    y, z : position of the ball-centre line relative to the mass centre [m]
    contact_angle : angle of the load line from the lateral (y) axis [rad], 0..pi/2
    normal : (ny, nz), unit direction of the force the balls push the block with
    balls : number of loaded balls N
    load_zone_length : distance between the centres of the first and last loaded ball [m]
        (the paper's L; ball pitch = L / (N - 1))
    x_offset : x position of the load-zone centre [m]
    interference : this row's preload as total ball approach [m], see :class:`Preload`
    """

    name: str
    y: float
    z: float
    contact_angle: float
    normal: tuple[float, float]
    balls: int
    load_zone_length: float
    x_offset: float = 0.0
    interference: float = 0.0

    @property
    def ball_pitch(self) -> float:
        """Distance between neighbouring ball centres [m]."""
        return self.load_zone_length / (self.balls - 1) if self.balls > 1 else 0.0

    @property
    def ball_x(self) -> np.ndarray:
        """x positions of the ball centres [m], evenly spread over the load zone."""
        return self.x_offset + (np.arange(self.balls) - (self.balls - 1) / 2) * self.ball_pitch


@dataclass(frozen=True)
class Preload:
    """How the balls are preloaded.

    The preload is given as the **interference** of each ball: its total elastic approach
    ``q`` (rail-side plus block-side contact deflection, along the contact normal) that the
    assembly would impose if the block stayed at its nominal position. A radial clearance
    ``c`` along the normal is the same with opposite sign (``q = -c``; a negative clearance is
    a preload). The block then settles where the ball forces balance, so the deflections at
    equilibrium differ from row to row where the rows differ (Eq. A3).

    Attributes
    ----------
    interference : default total approach of every ball [m] (rows may override)
    given_as : "interference" or "clearance", how the user gave it
    """

    interference: float
    given_as: str = "interference"


@dataclass(frozen=True)
class RigidBody:
    """Mass and inertia of the LM block and payload, about their mass centre.

    Attributes
    ----------
    mass : M [kg]
    inertia : 3x3 inertia tensor about the mass centre [kg m^2], as nested tuples
    """

    mass: float
    inertia: tuple[tuple[float, float, float], ...]

    @property
    def inertia_matrix(self) -> np.ndarray:
        return np.array(self.inertia, dtype=float)

    @property
    def mass_matrix(self) -> np.ndarray:
        """6x6 rigid-body mass matrix in (x, y, z, rx, ry, rz)."""
        return rigid_mass_matrix(self.mass, self.inertia_matrix)


def rigid_mass_matrix(mass: float, inertia) -> np.ndarray:
    """6x6 rigid-body mass matrix about the mass centre in (x, y, z, rx, ry, rz) [kg, kg m^2]."""
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[3:, 3:] = np.asarray(inertia, dtype=float).reshape(3, 3)
    return M


@dataclass(frozen=True)
class ExternalLoad:
    """External load on the block at its mass centre (x force is carried by friction, not balls).

    Attributes
    ----------
    fy, fz : forces [N]
    mx, my, mz : moments about the mass centre [N m]
    """

    fy: float = 0.0
    fz: float = 0.0
    mx: float = 0.0
    my: float = 0.0
    mz: float = 0.0

    @property
    def vector(self) -> np.ndarray:
        """Generalized load in (x, y, z, rx, ry, rz) [N, N m]."""
        return np.array([0.0, self.fy, self.fz, self.mx, self.my, self.mz])

    @property
    def is_zero(self) -> bool:
        return not np.any(self.vector)


@dataclass(frozen=True)
class Case:
    """A complete description of one guide and carriage.

    Attributes
    ----------
    name : case name
    ball_diameter : D [m]
    ball_material, rail_material, block_material : materials
    rail_groove_radius, block_groove_radius : groove radii [m] (conformity = radius / D)
    rows : the rows of loaded balls
    preload : the preload
    body : mass and inertia
    load : external load
    contact_law : "foundation", "hertz" or "hamrock-brewe"
    contact_stiffness_factor : multiplies each contact's load coefficient C (1 = the law as is)
    description : free text
    sources : where each value came from, by field path (parameter sets)
    sections : the case file's other sections, read and checked by the schema
        (:mod:`lmguide.case.sections`), by name: ``sections["solid"]`` is a
        :class:`~lmguide.case.schema.SectionValues` in SI
    file_mass_centre : the mass centre of block and payload in the case file's frame [m]; the case's
        coordinates are measured from it
    """

    name: str
    ball_diameter: float
    ball_material: Material
    rail_material: Material
    block_material: Material
    rail_groove_radius: float
    block_groove_radius: float
    rows: tuple[Row, ...]
    preload: Preload
    body: RigidBody
    load: ExternalLoad = ExternalLoad()
    contact_law: str = "hertz"
    contact_stiffness_factor: float = 1.0
    description: str = ""
    sources: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    sections: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))
    file_mass_centre: tuple[float, float, float] = (0.0, 0.0, 0.0)

    @property
    def n_balls(self) -> int:
        return sum(r.balls for r in self.rows)

    @property
    def rail_conformity(self) -> float:
        return self.rail_groove_radius / self.ball_diameter

    @property
    def block_conformity(self) -> float:
        return self.block_groove_radius / self.ball_diameter

    def replace(self, **changes) -> "Case":
        """A copy with fields replaced (validated again)."""
        from .validate import validate_case

        new = dataclasses.replace(self, **changes)
        validate_case(new)
        return new

    def with_load(self, load: ExternalLoad) -> "Case":
        return self.replace(load=load)

    def with_preload(self, interference: float) -> "Case":
        """The same case with every row preloaded by ``interference`` [m] (total ball approach)."""
        rows = tuple(dataclasses.replace(r, interference=interference) for r in self.rows)
        return self.replace(preload=Preload(interference), rows=rows)

    def with_contact_scale(self, factor: float) -> "Case":
        return self.replace(contact_stiffness_factor=factor)

    def __repr__(self) -> str:
        return (f"Case({self.name!r}: {len(self.rows)} rows, {self.n_balls} balls of "
                f"{self.ball_diameter * 1e3:.4g} mm, conformity {self.rail_conformity:.3f}/"
                f"{self.block_conformity:.3f}, preload {self.preload.interference * 1e6:.3g} um, "
                f"M = {self.body.mass:.4g} kg, law {self.contact_law})")
