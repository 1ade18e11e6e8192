"""Studies of a machine axis: paths into ``[axis]``, outputs by name, each design through the axis API.

A base case with an ``[axis]`` section is studied design by design: every design is one call of
:func:`lmguide.assembly.solve_axis` (and :func:`lmguide.modal.axis.axis_modes` where a frequency is
asked for) on the axis the design describes, inside the chunk a worker runs. The batched kernels of
:mod:`lmguide.studies.evaluate` are for single carriages; an axis couples every carriage through the
table, so it runs the per-design API (``benchmarks/bench_study.py`` measures its designs per second).

A design's axis is built the way the edited case file would be read:

* a carriage-type path (``ball.diameter``, ``preload.interference``, ``rows[2].contact_angle``, ...: the
  default type, the file's top-level guide) edits the file (:func:`lmguide.studies.paths.set_path`) and
  reads it again (:func:`lmguide.case.case_from_dict`, :func:`lmguide.assembly.axis_from_case`), once per
  distinct set of such values in a chunk;
* an axis path replaces the value in the axis's dataclasses (carriage x, rail y and z, the drive's
  stiffness, a named point, a load-case force, moment, gravity or acceleration component) in SI, as the
  reader would set it, or, for the table, reads the edited ``[axis.table]`` with the reader's own
  :func:`lmguide.case.sections.axis.read_table_body`; carriages are then checked against their rails and
  each other as the reader checks them.

Both are tested against the case file edited at the path and read by the loader.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from collections import OrderedDict
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from ..errors import ConvergenceError, InputError, LmguideError, unknown_name
from ..units import to_si
from .outputs import expand_names
from .validity import CARRIAGE_STATUS, HARD_STATUS, SOFT_BITS
from .paths import CasePath, parse_path, set_path

__all__ = ["axis_paths", "AxisBase", "AxisOutput", "axis_outputs", "expand_axis_outputs", "evaluate_axis_chunk",
           "AXIS_STATUS"]

DOF = ("x", "y", "z", "rx", "ry", "rz")
_DOF_UNIT = {"x": "m", "y": "m", "z": "m", "rx": "rad", "ry": "rad", "rz": "rad"}
_COMPONENTS = (("fy_n", "N", "lateral force Fy"), ("fz_n", "N", "vertical force Fz (< 0 presses onto the rail)"),
               ("mx_nm", "N m", "rolling moment Mx"), ("my_nm", "N m", "pitching moment My"),
               ("mz_nm", "N m", "yawing moment Mz"))

#: Status of an axis design: 0 solved; 1 iteration limit; 2 the load lifts the table off the balls;
#: 4 the case refuses the design (a carriage off its rail or over another); 5 to 8 a carriage's most loaded
#: ball past a hard validity limit of its contact law (the codes of a single-carriage study,
#: :data:`~lmguide.studies.validity.HARD_STATUS`); 9 a ball load past the range of floating point.
AXIS_STATUS = {0: "solved", 1: "iteration limit", 2: "no equilibrium (the load lifts off the balls)",
               4: "the case refuses this design",
               **{code: text for code, text in CARRIAGE_STATUS.items() if code in HARD_STATUS.values()},
               9: "a ball load past the range of floating point (past every validity limit)"}


def _list(x) -> list:
    return x if isinstance(x, list) else []


def _has_vector(tab: dict, key: str) -> bool:
    v = tab.get(key)
    if isinstance(v, dict) and "value" in v:
        v = v["value"]
    return isinstance(v, list) and len(v) == 3


def axis_paths(raw: dict) -> list[CasePath]:
    """The ``axis.*`` paths a study can vary on the case file ``raw`` (where the file gives the value)."""
    ax = raw.get("axis", {})
    out: list[CasePath] = []
    for i, _ in enumerate(_list(ax.get("carriages"))):
        out.append(CasePath(f"axis.carriages[{i}].x", "length", "axis_carriage_x", i))
    for i, _ in enumerate(_list(ax.get("rails"))):
        out.append(CasePath(f"axis.rails[{i}].y", "length", "axis_rail_y", i))
        out.append(CasePath(f"axis.rails[{i}].z", "length", "axis_rail_z", i))
    if isinstance(ax.get("drive"), dict):
        out.append(CasePath("axis.drive.stiffness", "stiffness", "axis_drive_stiffness", minimum=0.0))
    table = ax.get("table")
    if isinstance(table, dict):
        if "boxes" in table:
            for i, box in enumerate(_list(table["boxes"])):
                if "density" in box:
                    out.append(CasePath(f"axis.table.boxes[{i}].density", "density", "axis_table", minimum=0.0))
                for key in ("size", "centre"):
                    if _has_vector(box, key):
                        for k in range(3):
                            out.append(CasePath(f"axis.table.boxes[{i}].{key}[{k}]", "length", "axis_table",
                                                minimum=0.0 if key == "size" else None))
        else:
            if "mass" in table:
                out.append(CasePath("axis.table.mass", "mass", "axis_table", minimum=0.0))
            for key in ("jx", "jy", "jz"):
                if key in table:
                    out.append(CasePath(f"axis.table.{key}", "inertia", "axis_table", minimum=0.0))
            if _has_vector(table, "mass_centre"):
                for k in range(3):
                    out.append(CasePath(f"axis.table.mass_centre[{k}]", "length", "axis_table"))
    points = ax.get("points")
    if isinstance(points, dict):
        for name in points:
            if _has_vector(points, name) and parse_path_ok(name):
                for k in range(3):
                    out.append(CasePath(f"axis.points.{name}[{k}]", "length", "axis_point", k))
    for i, lc in enumerate(_list(ax.get("load_cases"))):
        for j, f in enumerate(_list(lc.get("forces"))):
            for key, dim in (("force", "force"), ("moment", "moment")):
                if _has_vector(f, key):
                    for k in range(3):
                        out.append(CasePath(f"axis.load_cases[{i}].forces[{j}].{key}[{k}]", dim, f"axis_load_{key}", k))
        for key in ("gravity", "acceleration"):
            if _has_vector(lc, key):
                for k in range(3):
                    out.append(CasePath(f"axis.load_cases[{i}].{key}[{k}]", "acceleration", f"axis_load_{key}", k))
    return out


def parse_path_ok(name: str) -> bool:
    """Whether a point name can be written in a path (a TOML bare key without dashes)."""
    try:
        return parse_path(name) == [name]
    except InputError:
        return False


def raw_value(raw: dict, cp: CasePath) -> float:
    """The value of an axis path in the case file ``raw``, in SI."""
    node = raw
    for k in parse_path(cp.path):
        if isinstance(k, int) and isinstance(node, dict) and "value" in node:
            node = node["value"]
        node = node[k]
    if isinstance(node, dict) and "value" in node:
        node = node["value"]
    return to_si(node, cp.dimension, cp.path)


def load_case_index(cp: CasePath) -> int | None:
    """The load case an ``axis.load_cases[i]...`` path belongs to (None for other paths)."""
    keys = parse_path(cp.path)
    return keys[2] if keys[:2] == ["axis", "load_cases"] else None


@dataclass(frozen=True)
class AxisOutput:
    """One output of an axis study: name, unit, meaning and ``compute(axis, statics, modes) -> float``."""

    name: str
    unit: str
    doc: str
    compute: object
    needs_modes: bool = False


def axis_outputs(axis) -> tuple[dict[str, AxisOutput], dict[str, tuple[str, ...]]]:
    """The outputs (name -> :class:`AxisOutput`) and groups (name -> output names) of ``axis``.

    ==================================  ====================================================================
    name                                value
    ==================================  ====================================================================
    ``freq_<mode>_hz``                  the table's rigid-body mode named ``bouncing``, ``pitching``,
                                        ``rolling``, ``yawing``, ``lateral`` (or ``translation``, on the
                                        drive) [Hz] (:func:`lmguide.modal.axis.axis_modes`; a design's
                                        modes are named together, each name once:
                                        :func:`lmguide.modal.axis.name_axis_modes`), NaN where the design
                                        has no mode of the name; group ``frequencies``
    ``k_<a>_<b>``                       tangent stiffness at the mass centre, a, b of x y z rx ry rz;
                                        groups ``stiffness_diagonal``, ``stiffness``
    ``displacement_<a>``                table motion at the mass centre at equilibrium; group ``displacement``
    ``deflection_<a>@<point>``          motion the load causes at a named point (from the preloaded state);
                                        groups ``deflection@<point>``, ``point_deflection``
    ``k_<a>_<a>@<point>``               tangent stiffness for loads at the point; groups
                                        ``stiffness_diagonal@<point>``, ``point_stiffness_diagonal``
    ``c_<a>_<a>@<point>``               tangent compliance for loads at the point (x row zero without a
                                        drive); groups ``compliance_diagonal@<point>``,
                                        ``point_compliance_diagonal``
    ``carriages[i].<c>``                carriage i's load, c of fy_n fz_n mx_nm my_nm mz_nm (vendors'
                                        convention, :class:`lmguide.assembly.CarriageLoad`), and its
                                        ``max_ball_load_n``; groups ``carriage_<c>`` (every carriage),
                                        ``carriage_loads`` (every component of every carriage)
    ``max_abs_carriage_<c>``            the largest magnitude of component c over the carriages
    ``max_ball_load_n``                 largest ball load of all carriages [N]
    ``max_contact_pressure_pa``         largest Hertz pressure, rail or block side [Pa]
    ``lift_off_count``                  balls of all carriages that carry no load
    ``drive_force_n``                   axial force in the drive (with a drive)
    ==================================  ====================================================================
    """
    outs: dict[str, AxisOutput] = {}
    groups: dict[str, tuple[str, ...]] = {}

    def add(o: AxisOutput, *group_names: str):
        outs[o.name] = o
        for g in group_names:
            groups[g] = groups.get(g, ()) + (o.name,)

    from ..modal.axis import AXIS_MODE_NAMES

    for m in AXIS_MODE_NAMES:
        if m == "translation" and axis.drive is None:
            continue
        add(AxisOutput(f"freq_{m}_hz", "Hz", f"frequency of the table's {m} mode (rigid table on the balls)",
                       (lambda m: lambda a, st, md: md.by_name().get(m, math.nan))(m), True), "frequencies")
    for i, a in enumerate(DOF):
        for j, b in enumerate(DOF):
            if j < i:
                continue
            trans = (i < 3) + (j < 3)
            unit = {2: "N/m", 1: "N/rad", 0: "N m/rad"}[trans]
            o = AxisOutput(f"k_{a}_{b}", unit, f"tangent stiffness {a}-{b} at the mass centre",
                           (lambda i, j: lambda ax, st, md: st.stiffness_matrix[i, j])(i, j))
            add(o, "stiffness", *(("stiffness_diagonal",) if i == j else ()))
    for i, a in enumerate(DOF):
        add(AxisOutput(f"displacement_{a}", _DOF_UNIT[a], f"table motion {a} at the mass centre at equilibrium",
                       (lambda i: lambda ax, st, md: st.displacement[i])(i)), "displacement")
    for p in axis.points_m:
        for i, a in enumerate(DOF):
            add(AxisOutput(f"deflection_{a}@{p}", _DOF_UNIT[a], f"motion {a} the load causes at point {p!r}",
                           (lambda p, i: lambda ax, st, md: st.deflection_at(p)[i])(p, i)),
                f"deflection@{p}", "point_deflection")
        for i, a in enumerate(DOF):
            unit = "N/m" if i < 3 else "N m/rad"
            add(AxisOutput(f"k_{a}_{a}@{p}", unit, f"tangent stiffness {a}-{a} for loads at point {p!r}",
                           (lambda p, i: lambda ax, st, md: st.stiffness_at(p)[i, i])(p, i)),
                f"stiffness_diagonal@{p}", "point_stiffness_diagonal")
        for i, a in enumerate(DOF):
            unit = "m/N" if i < 3 else "rad/(N m)"
            add(AxisOutput(f"c_{a}_{a}@{p}", unit, f"tangent compliance {a}-{a} for loads at point {p!r} "
                           "(its inverse is the point's stiffness in that direction alone)",
                           (lambda p, i: lambda ax, st, md: st.compliance_at(p)[i, i])(p, i)),
                f"compliance_diagonal@{p}", "point_compliance_diagonal")
    for c, (key, unit, doc) in enumerate(_COMPONENTS):
        for i, car in enumerate(axis.carriages):
            add(AxisOutput(f"carriages[{i}].{key}", unit, f"{doc} on carriage {car.name!r}",
                           (lambda i, c: lambda ax, st, md: st.carriages[i].components[c])(i, c)),
                f"carriage_{key}", "carriage_loads")
        add(AxisOutput(f"max_abs_carriage_{key}", unit, f"largest |{doc.split(' (')[0]}| over the carriages",
                       (lambda c: lambda ax, st, md: max(abs(car.components[c]) for car in st.carriages))(c)))
    for i, car in enumerate(axis.carriages):
        add(AxisOutput(f"carriages[{i}].max_ball_load_n", "N", f"largest ball load of carriage {car.name!r}",
                       (lambda i: lambda ax, st, md: st.carriages[i].max_ball_load_n)(i)), "carriage_ball_loads")
    add(AxisOutput("max_ball_load_n", "N", "largest ball load of all carriages",
                   lambda ax, st, md: float(st.balls.load_n.max())))
    add(AxisOutput("max_contact_pressure_pa", "Pa", "largest maximum contact pressure (rail or block side)",
                   lambda ax, st, md: float(max(st.rail_pressure_pa.max(), st.block_pressure_pa.max()))))
    add(AxisOutput("lift_off_count", "-", "balls of all carriages carrying no load",
                   lambda ax, st, md: int((st.balls.load_n <= 0).sum())))
    if axis.drive is not None:
        add(AxisOutput("drive_force_n", "N", "axial force in the drive", lambda ax, st, md: st.drive_force_n))
    return outs, groups


def expand_axis_outputs(names, axis, field: str = "study.outputs") -> tuple[str, ...]:
    """Output names of an axis study with groups expanded, in the order given, each once."""
    outs, groups = axis_outputs(axis)
    return expand_names(names, outs, groups, "output of an axis study", field)


@dataclass(frozen=True)
class AxisBase:
    """The base axis of a study and what a design needs to vary it (see the module docstring).

    Attributes
    ----------
    raw : the case file (parsed TOML)
    axis : the base case's axis
    load_case : name of the load case the study solves
    """

    raw: dict
    axis: object
    load_case: str
    _cache: OrderedDict = field(default_factory=OrderedDict, repr=False, compare=False)

    @classmethod
    def build(cls, raw: dict, load_case: str | None) -> "AxisBase":
        from ..assembly import axis_from_case
        from ..case import case_from_dict

        axis = axis_from_case(case_from_dict(raw))
        names = [lc.name for lc in axis.load_cases]
        if load_case is not None and load_case not in names:
            raise unknown_name("load case of the axis", load_case, names, "study.load_case")
        return cls(raw, axis, load_case if load_case is not None else axis.load_case().name)

    @property
    def load_case_index(self) -> int | None:
        for i, lc in enumerate(self.axis.load_cases):
            if lc.name == self.load_case:
                return i
        return None

    def _typed_axis(self, paths, values):
        """The axis with the carriage-type paths set (the file edited and read again), cached."""
        if not paths:
            return self.axis
        key = tuple(float(v) for v in values)
        hit = self._cache.get(key)
        if hit is None:
            from ..assembly import axis_from_case
            from ..case import case_from_dict

            raw = self.raw
            for p, v in zip(paths, values):
                raw = set_path(raw, p, v)
            hit = axis_from_case(case_from_dict(raw))
            self._cache[key] = hit
            if len(self._cache) > 256:
                self._cache.popitem(last=False)
        return hit

    def design_axis(self, paths: list[CasePath], values: np.ndarray):
        """The axis of one design: ``values`` (len(paths),) in SI."""
        from ..assembly.description import _check_layout
        from ..case.sections.axis import read_table_body

        typed = [(p, v) for p, v in zip(paths, values) if not p.target.startswith("axis_")]
        axis = self._typed_axis([p for p, _ in typed], [v for _, v in typed])
        carriages, rails = list(axis.carriages), list(axis.rails)
        drive, points, table = axis.drive, dict(axis.points_m), None
        lcs = list(axis.load_cases)
        moved = False
        for p, v in zip(paths, values):
            t, v = p.target, float(v)
            if not t.startswith("axis_"):
                continue
            keys = parse_path(p.path)
            if t == "axis_carriage_x":
                carriages[p.index] = dataclasses.replace(carriages[p.index], x_m=v)
                moved = True
            elif t in ("axis_rail_y", "axis_rail_z"):
                rails[p.index] = dataclasses.replace(rails[p.index], **{f"{t[-1]}_m": v})
            elif t == "axis_drive_stiffness":
                drive = dataclasses.replace(drive, stiffness_n_per_m=v)
            elif t == "axis_point":
                name = keys[2]
                xyz = list(points[name])
                xyz[p.index] = v
                points[name] = tuple(xyz)
            elif t == "axis_table":
                if table is None:
                    table = {"axis": {"table": copy.deepcopy(self.raw["axis"]["table"])}}
                table = set_path(table, p, v)
            elif t.startswith("axis_load_"):
                i = keys[2]
                lc = lcs[i]
                if t in ("axis_load_force", "axis_load_moment"):
                    j = keys[4]
                    attr = "force_n" if t == "axis_load_force" else "moment_nm"
                    forces = list(lc.forces)
                    vec = list(getattr(forces[j], attr))
                    vec[p.index] = v
                    forces[j] = dataclasses.replace(forces[j], **{attr: tuple(vec)})
                    lcs[i] = dataclasses.replace(lc, forces=tuple(forces))
                else:
                    attr = "gravity_m_s2" if t == "axis_load_gravity" else "acceleration_m_s2"
                    vec = list(getattr(lc, attr))
                    vec[p.index] = v
                    lcs[i] = dataclasses.replace(lc, **{attr: tuple(vec)})
            else:  # pragma: no cover - axis_paths makes only the targets above
                raise AssertionError(t)
        changes = dict(carriages=tuple(carriages), rails=tuple(rails), drive=drive,
                       points_m=MappingProxyType(points), load_cases=tuple(lcs))
        if table is not None:
            body, centre = read_table_body({"table": table["axis"]["table"]})
            changes.update(table=body, table_centre_m=tuple(float(c) for c in centre))
        axis = dataclasses.replace(axis, **changes)
        if moved:
            _check_layout(axis)
        return axis


def evaluate_axis_chunk(base: AxisBase, paths: list[CasePath], values: np.ndarray,
                        outputs: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The named outputs (:func:`axis_outputs`) of every design, plus ``status`` (:data:`AXIS_STATUS`) and
    ``soft_limits`` (the :data:`~lmguide.studies.validity.SOFT_BITS` of the soft validity limits a carriage's
    most loaded ball is past, as the statics warns of them): one :func:`~lmguide.assembly.solve_axis` (and
    :func:`~lmguide.modal.axis.axis_modes`) per design."""
    from ..assembly import solve_axis
    from ..contact import ValidityError
    from ..modal.axis import axis_modes

    d = values.shape[0]
    outs, _ = axis_outputs(base.axis)
    need_modes = any(outs[o].needs_modes for o in outputs)
    cols = {o: np.full(d, np.nan) for o in outputs}
    status = np.zeros(d, dtype=np.int8)
    soft = np.zeros(d, dtype=np.uint8)
    for k in range(d):
        try:
            axis = base.design_axis(paths, values[k])
            st = solve_axis(axis, base.load_case)
            modes = axis_modes(axis, st) if need_modes else None
        except ConvergenceError as exc:
            status[k] = 2 if "lifts" in str(exc) else 1
            continue
        except ValidityError as exc:
            status[k] = HARD_STATUS[exc.limit] if exc.limit in HARD_STATUS else 9
            continue
        except LmguideError:  # the loader or the layout check refuses this design's values
            status[k] = 4
            continue
        for key in st.soft_limits:
            soft[k] |= SOFT_BITS[key]
        for o in outputs:
            cols[o][k] = outs[o].compute(axis, st, modes)
    for o in outputs:
        if o == "lift_off_count":
            cols[o] = np.where(status == 0, np.nan_to_num(cols[o], nan=-1), -1).astype(np.int32)
    cols["status"] = status
    cols["soft_limits"] = soft
    return cols
