"""The paper's Table 2, reproduced: experiment, the paper's models and lmguide's, side by side."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..ballset import solve_equilibrium
from ..case import Case
from ..modal.closed_form import closed_form_modes
from ..modal.rigid import rigid_modes
from ..parameters.paper_data import TABLE2_MODES, paper_data
from .contact_angle_term import ContactAngleTerm, contact_angle_term
from .lower_angle_condition import LowerAngleCondition, lower_angle_condition
from .stiffness_finding import StiffnessFinding, stiffness_finding

__all__ = ["PAPER_TABLE2", "MODES", "COLUMNS", "Table2Row", "Table2", "reproduce_table2"]

#: Modes of Table 2 in the paper's order.
MODES = TABLE2_MODES

#: Table 2 of the paper [Hz]: experiment, Theory (Eqs 13-18), FEM I (rigid), FEM II (solid), read from
#: the paper's data file (:mod:`lmguide.parameters.paper_data`).
PAPER_TABLE2 = paper_data().table2


#: lmguide's columns: which model and which ball springs each one uses.
COLUMNS = {
    "theory": {"model": "closed-form", "springs": "continuous rows of normal springs (Eqs. 13-18)"},
    "fem_rigid": {"model": "rigid", "springs": "normal"},
    "fem_solid": {"model": "solid", "springs": "normal"},
    "fem_rigid_tangent": {"model": "rigid", "springs": "tangent"},
}


@dataclass(frozen=True)
class Table2Row:
    """One mode of Table 2 [Hz]; ``None`` where a model was not run."""

    mode: str
    experiment_hz: float
    paper_hz: dict
    lmguide_hz: dict

    def difference_pct(self, model: str, reference: str = "paper") -> float | None:
        """lmguide's ``model`` against the paper's same column (or the experiment) [%]."""
        ours = self.lmguide_hz.get(model)
        paper_column = {"fem_rigid_tangent": "fem_rigid"}.get(model, model)
        ref = self.experiment_hz if reference == "experiment" else self.paper_hz.get(paper_column)
        if ours is None or ref is None:
            return None
        return 100.0 * (ours / ref - 1.0)


@dataclass(frozen=True)
class Table2:
    """The reproduced Table 2.

    Attributes
    ----------
    case : case name
    rows : one :class:`Table2Row` per mode
    finding : how the contact law's stiffness compares with what Table 2 implies (both preload readings)
    contact_angle : the contact-angle term's effect on rolling, at the stated and the Hertz-equivalent preload
    lower_angle : which lower contact angles the rebuilt rows allow (``None`` where the fit does not apply)
    notes : what each lmguide column is
    solid_result : the solid model's full result behind the FEM II column (``None`` if not run)
    """

    case: str
    rows: tuple[Table2Row, ...]
    finding: StiffnessFinding
    contact_angle: ContactAngleTerm | None = None
    lower_angle: LowerAngleCondition | None = None
    notes: tuple[str, ...] = field(default_factory=tuple)
    solid_result: object = field(default=None, repr=False, compare=False)

    def findings(self) -> tuple[str, ...]:
        """Each finding as a sentence stating its assumption."""
        out = [self.finding.sentence()]
        if self.contact_angle is not None:
            out.append(self.contact_angle.sentence())
        if self.lower_angle is not None:
            out.append(self.lower_angle.sentence())
        return tuple(out)

    def to_dict(self) -> dict:
        modes = []
        for r in self.rows:
            d = {"mode": r.mode, "experiment_hz": r.experiment_hz, "paper_hz": dict(r.paper_hz),
                 "lmguide_hz": dict(r.lmguide_hz),
                 "difference_pct": {m: r.difference_pct(m) for m in r.lmguide_hz},
                 "difference_from_experiment_pct": {m: r.difference_pct(m, "experiment") for m in r.lmguide_hz}}
            modes.append(d)
        return {"case": self.case, "columns": COLUMNS, "modes": modes, "finding": self.finding.to_dict(),
                "contact_angle_term": None if self.contact_angle is None else self.contact_angle.to_dict(),
                "lower_contact_angle": None if self.lower_angle is None else self.lower_angle.to_dict(),
                "findings": list(self.findings()), "notes": list(self.notes)}

    def __repr__(self) -> str:
        lines = [f"Table2({self.case!r}; Hz: experiment | paper theory, FEM I, FEM II | lmguide theory, FEM I, FEM II)"]
        for r in self.rows:
            ours = [r.lmguide_hz.get(m) for m in ("theory", "fem_rigid", "fem_solid")]
            lines.append(f"  {r.mode:13s} {r.experiment_hz:7.1f} | " + " ".join(f"{v:7.1f}" for v in r.paper_hz.values())
                         + " | " + " ".join("      -" if v is None else f"{v:7.1f}" for v in ours))
        return "\n".join(lines)

    def plot(self, ax=None):
        from ..plotting.core import plot_table2

        return plot_table2(self, ax=ax)


def _solid_column(case: Case, eq, progress=None) -> tuple[dict | None, str, object]:
    """lmguide's FEM II column, from the solid model when the case describes the solid geometry."""
    from ..modal.solid import solid_modes

    if "solid" not in case.sections:
        return None, "fem_solid: the case has no [solid] section describing the block geometry", None
    res = solid_modes(case, eq, progress=progress, springs="normal")  # the paper's FEM II springs
    named: dict[str, float] = {}
    for name, f, flex, free in zip(res.mode_names, res.freq_hz, res.flexible, res.free):
        if name in MODES and not flex and not free:
            named.setdefault(name, float(f))
    return named, (f"fem_solid: LM block and payload as {res.element} solids ({res.n_elements} elements, "
                   f"{res.n_dof} dof) on {res.n_springs} linear normal ball springs k n n^T (as the paper's FEM II); "
                   f"solver {res.solver}, {res.factorization}; modes named from their rigid-body projection, "
                   "flexible ones left out"), res


def reproduce_table2(case: Case, *, solid: bool = True, progress=None) -> Table2:
    """Run lmguide's models on ``case`` (normally ``get_case('yi2007')``) and lay them beside Table 2.

    Parameters
    ----------
    solid
        Also run the solid model (FEM II) where the case has a ``[solid]`` section.
    progress
        Optional callable told the solid model's stages ("meshing", "assembly", "solution", "done").
    """
    eq = solve_equilibrium(case)
    theory = closed_form_modes(case, eq).by_name()
    rigid = rigid_modes(case, eq, springs="normal").by_name()
    tangent = rigid_modes(case, eq, springs="tangent").by_name()
    notes = [
        "theory: closed form, Eqs. (13)-(18), continuous rows; the yi2007 inputs are fitted to the paper's "
        "Theory column (see lmguide.parameters.fit_yi2007)",
        "fem_rigid: rigid block on 56 discrete linear normal ball springs k n n^T (the paper's FEM I), "
        "predicted from the same inputs, not fitted; `lmguide modal --springs normal` gives the same",
        "fem_rigid_tangent: as fem_rigid with each ball's full tangent stiffness, including the stiffness of "
        "the contact-angle change, which the paper's linear springs leave out (`lmguide modal`'s default, "
        "--springs tangent)",
    ]
    solid_hz = solid_res = None
    if solid:
        solid_hz, note, solid_res = _solid_column(case, eq, progress)
        notes.append(note)
    else:
        notes.append("fem_solid: not run (--no-solid)")
    rows = []
    for mode in MODES:
        exp, p_theory, p_rigid, p_solid = PAPER_TABLE2[mode]
        ours = {"theory": theory.get(mode), "fem_rigid": rigid.get(mode),
                "fem_solid": None if solid_hz is None else solid_hz.get(mode),
                "fem_rigid_tangent": tangent.get(mode)}
        rows.append(Table2Row(mode, exp, {"theory": p_theory, "fem_rigid": p_rigid, "fem_solid": p_solid}, ours))
    finding = stiffness_finding(case, eq)
    return Table2(case.name, tuple(rows), finding, contact_angle_term(case, finding.hertz_equivalent_preload_m, eq),
                  lower_angle_condition(case), tuple(notes), solid_res)
