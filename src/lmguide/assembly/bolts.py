"""Axial stiffness of a rail's bolted joint estimated by VDI 2230 Part 1 (bolt and clamped-part resilience).

A rail is held by socket head cap screws (ISO 4762) through its foot into tapped holes in the base: a
tapped thread joint (VDI 2230-1:2015, "ESV", Einschraubverbindung). While the joint stays closed the
bolt and the clamped rail foot act in parallel on a load at the rail (taken as introduced under the
head, n = 1 in VDI 2230's terms, the most compliant introduction), so the normal stiffness of one
joint is

    k = 1 / delta_S + 1 / delta_P

with the resiliences (VDI 2230-1:2015, Sec. 5.1):

* bolt, ``delta_S = delta_SK + delta_Gew + delta_GM``: the head ``l_SK / (E_S A_N)`` with
  ``l_SK = 0.4 d`` (socket head), the clamped length as free thread ``l_K / (E_S A_d3)`` (a fully
  threaded bolt: the more compliant case; a shank would be ``l / (E_S A_N)``), the engaged thread
  ``0.5 d / (E_S A_d3)`` and the base's tapped thread ``0.33 d / (E_M A_N)`` (ESV), with
  ``A_N = pi d^2 / 4`` and ``A_d3 = pi d3^2 / 4``, ``d3 = d - 1.22687 P`` (ISO 724);
* clamped part, the deformation cone from the head's bearing diameter ``d_W`` with
  ``tan(phi) = 0.348 + 0.013 ln(l_K / d_W) + 0.193 ln(D_A / d_W)`` (ESV, w = 2), limited by the
  substitute outer diameter ``D_A`` (the rail foot's width, or the bolt pitch if smaller): a full
  cone where ``D_A >= d_W + 2 l_K tan(phi)``,

      delta_P = 2 ln[(d_W + d_h)(d_W + w l_K tan phi - d_h) / ((d_W - d_h)(d_W + w l_K tan phi + d_h))]
                / (w E_P pi d_h tan phi),

  a cone and a sleeve otherwise, and a sleeve alone where ``D_A <= d_W``.

It is an estimate, and the output says so: the contact of the rail foot on the base (surface
roughness, flatness), the base's compliance beyond the tapped thread and the preload's level (the
joint must stay closed) are not in it. The shear stiffness of a friction-locked foot has no such
formula in VDI 2230: it stays the user's value.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..case.fasteners import BOLT_SIZES, BoltGeometry
from ..errors import CaseError

__all__ = ["BOLT_SIZES", "BoltGeometry", "BoltedJointStiffness", "bolted_joint_stiffness"]


@dataclass(frozen=True)
class BoltedJointStiffness:
    """One bolted joint's normal stiffness and its parts (VDI 2230-1 estimate).

    Attributes
    ----------
    bolt : the screw
    clamp_length_m : clamped length l_K (the rail foot under the head) [m]
    outer_diameter_m : substitute outer diameter D_A of the clamped part [m]
    tan_phi : tangent of the deformation cone's half angle
    bolt_resilience_m_per_n, part_resilience_m_per_n : delta_S and delta_P [m/N]
    stiffness_n_per_m : 1/delta_S + 1/delta_P [N/m]
    form : "cone", "cone and sleeve" or "sleeve"
    """

    bolt: BoltGeometry
    clamp_length_m: float
    outer_diameter_m: float
    tan_phi: float
    bolt_resilience_m_per_n: float
    part_resilience_m_per_n: float
    stiffness_n_per_m: float
    form: str

    @property
    def source(self) -> str:
        return (f"estimated: VDI 2230-1 (2015) bolt and clamped-part resilience, tapped thread joint, {self.bolt.name} "
                f"socket head (ISO 4762), l_K = {self.clamp_length_m * 1e3:.4g} mm, D_A = "
                f"{self.outer_diameter_m * 1e3:.4g} mm ({self.form}): delta_S = {self.bolt_resilience_m_per_n:.3g} m/N, "
                f"delta_P = {self.part_resilience_m_per_n:.3g} m/N; foot-to-base contact not included")

    def to_dict(self) -> dict:
        return {"bolt": self.bolt.name, "clamp_length_m": self.clamp_length_m, "outer_diameter_m": self.outer_diameter_m,
                "tan_phi": self.tan_phi, "bolt_resilience_m_per_n": self.bolt_resilience_m_per_n,
                "part_resilience_m_per_n": self.part_resilience_m_per_n, "stiffness_n_per_m": self.stiffness_n_per_m,
                "form": self.form, "source": self.source}


def _bolt_resilience(b: BoltGeometry, l_k: float, e_bolt: float, e_base: float) -> float:
    a_n = math.pi * b.d_m ** 2 / 4
    a_d3 = math.pi * b.minor_diameter_m ** 2 / 4
    head = 0.4 * b.d_m / (e_bolt * a_n)
    free_thread = l_k / (e_bolt * a_d3)
    engaged = 0.5 * b.d_m / (e_bolt * a_d3)
    tapped = 0.33 * b.d_m / (e_base * a_n)
    return head + free_thread + engaged + tapped


def _part_resilience(d_w: float, d_h: float, l_k: float, d_a: float, e_part: float) -> tuple[float, float, str]:
    w = 2.0  # tapped thread joint: one cone from the head to the interface
    if d_a <= d_w:
        return 4 * l_k / (e_part * math.pi * (d_a ** 2 - d_h ** 2)), float("nan"), "sleeve"
    t = 0.348 + 0.013 * math.log(l_k / d_w) + 0.193 * math.log(d_a / d_w)
    d_gr = d_w + w * l_k * t
    if d_a >= d_gr:
        log = math.log((d_w + d_h) * (d_gr - d_h) / ((d_w - d_h) * (d_gr + d_h)))
        return 2 * log / (w * e_part * math.pi * d_h * t), t, "cone"
    log = math.log((d_w + d_h) * (d_a - d_h) / ((d_w - d_h) * (d_a + d_h)))
    cone = 2 / (w * d_h * t) * log
    sleeve = 4 / (d_a ** 2 - d_h ** 2) * (l_k - (d_a - d_w) / (w * t))
    return (cone + sleeve) / (e_part * math.pi), t, "cone and sleeve"


def bolted_joint_stiffness(bolt: str, clamp_length_m: float, outer_diameter_m: float, *, e_bolt_pa: float,
                           e_rail_pa: float, e_base_pa: float, field: str = "bolt_size",
                           outer_field: str | None = None) -> BoltedJointStiffness:
    """Normal stiffness of one rail bolt's joint by VDI 2230-1 (see the module docstring).

    Parameters
    ----------
    bolt : a key of :data:`BOLT_SIZES` ("M6", ...)
    clamp_length_m : l_K, the rail foot's thickness under the head [m]
    outer_diameter_m : D_A, the rail foot's width (or the bolt pitch where smaller) [m]
    e_bolt_pa, e_rail_pa, e_base_pa : Young's moduli of the bolt, the rail (clamped part) and the base
        (tapped thread) [Pa]
    field : the bolt size's field; the clamped length's and the foot width's are its siblings
    outer_field : the field ``outer_diameter_m`` was taken from (default the foot width's; the bolt pitch's
        where that is the smaller)
    """
    if bolt not in BOLT_SIZES:
        from ..errors import unknown_name

        raise unknown_name("bolt size", bolt, tuple(BOLT_SIZES), field)
    b = BOLT_SIZES[bolt]
    base = field.rsplit(".", 1)[0] + "." if "." in field else ""
    if not (math.isfinite(clamp_length_m) and 0.2 * b.d_m <= clamp_length_m <= 20 * b.d_m):
        raise CaseError(f"got {clamp_length_m * 1e3:.6g} mm; expected a clamped length from 0.2 d to 20 d of the "
                        f"{bolt} bolt ({0.2 * b.d_m * 1e3:.3g} to {20 * b.d_m * 1e3:.3g} mm)", base + "bolt_clamp_length")
    if not (math.isfinite(outer_diameter_m) and outer_diameter_m > b.hole_m):
        raise CaseError(f"got {outer_diameter_m * 1e3:.6g} mm; expected more than the {bolt} bolt's hole "
                        f"({b.hole_m * 1e3:.3g} mm, ISO 273): the clamped part around the hole (the rail foot's width, "
                        "or the bolt pitch where smaller) must be wider than the hole",
                        outer_field if outer_field is not None else base + "foot_width")
    ds = _bolt_resilience(b, clamp_length_m, e_bolt_pa, e_base_pa)
    dp, t, form = _part_resilience(b.head_m, b.hole_m, clamp_length_m, outer_diameter_m, e_rail_pa)
    return BoltedJointStiffness(b, clamp_length_m, outer_diameter_m, t, ds, dp, 1 / ds + 1 / dp, form)
