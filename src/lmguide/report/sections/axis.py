"""The axis (when the case has [axis]): every carriage's load in every load case, the deflection and
stiffness at the named points, and the table's modes on all the carriages."""

from __future__ import annotations

import numpy as np

from ..page import Absent, Figure, ReportSection, SectionContent, Table, Text


def _g(v: float, scale: float) -> str:
    """``v`` to 4 digits, 0 where it is round-off (below 1e-9 of the quantity's ``scale``)."""
    return "0" if abs(v) <= 1e-9 * scale else f"{v:.4g}"


def render(ctx) -> SectionContent:
    if "axis" not in ctx.case.sections:
        return SectionContent((Absent("One carriage: the case has no [axis] table (rails, carriages, a table and "
                                      "load cases), so there are no carriage loads to share out."),))
    import plotly.graph_objects as go

    from ...assembly import axis_from_case, solve_axis
    from ...assembly.statics import prepare
    from ...modal.axis import axis_modes

    axis = axis_from_case(ctx.case)
    balls = prepare(axis)  # shared by every load case
    statics = [solve_axis(axis, lc.name, balls=balls) for lc in axis.load_cases]
    items = [Text(f"{len(axis.carriages)} carriages on {len(axis.rails)} rails; "
                  f"{len(axis.load_cases)} load cases solved on every ball of every carriage (the table rigid, "
                  "statically indeterminate). Forces and moments are those the table exerts on each carriage, "
                  "in its frame at its reference point; Fz < 0 presses it onto its rail.")]
    rows = []
    for st in statics:
        f_scale = max(max(abs(c.fy_n), abs(c.fz_n)) for c in st.carriages) or 1.0
        m_scale = f_scale * 1.0  # moments compared with a force times 1 m
        for c in st.carriages:
            rows.append((st.load_case, c.name, _g(c.fy_n, f_scale), _g(c.fz_n, f_scale), _g(c.mx_nm, m_scale),
                         _g(c.my_nm, m_scale), _g(c.mz_nm, m_scale), f"{c.balls_in_contact}/{c.n_balls}",
                         f"{c.max_ball_load_n:.4g}",
                         f"{max(c.max_rail_pressure_pa, c.max_block_pressure_pa) / 1e6:.4g}"))
    items.append(Table(("load case", "carriage", "Fy [N]", "Fz [N]", "Mx [N m]", "My [N m]", "Mz [N m]",
                        "balls carrying", "max ball load [N]", "max pressure [MPa]"), tuple(rows),
                       caption="Carriage loads"))
    fig = go.Figure()
    names = [c.name for c in axis.carriages]
    for st in statics:
        fig.add_trace(go.Bar(x=names, y=[-c.fz_n for c in st.carriages], name=st.load_case))
    fig.update_layout(barmode="group", height=380, yaxis_title="-Fz, radial load on the carriage [N]",
                      title="Radial load per carriage and load case", margin=dict(t=40))
    items.append(Figure(fig, "Positive: pressing the carriage onto its rail; negative: pulling it off (reverse radial)."))
    points = sorted(axis.points_m)
    if points:
        prow = []
        for st in statics:
            for p in points:
                d = st.deflection_at(p)
                k = np.diag(st.stiffness_at(p))
                d_scale = float(np.max(np.abs(d[:3]))) or 1.0
                prow.append((st.load_case, p, *(_g(v * 1e6, d_scale * 1e6) for v in d[:3]),
                             *(f"{v / 1e6:.4g}" for v in k[1:3])))
        items.append(Table(("load case", "point", "dx [um]", "dy [um]", "dz [um]", "k_yy [N/um]", "k_zz [N/um]"),
                           tuple(prow), caption="Deflection from the preloaded state and stiffness at the named points"))
    modes = axis_modes(axis, statics[0] if statics else None)
    items.append(Table(("#", "mode", "frequency [Hz]", "purity"),
                       tuple((str(i + 1), n.name, f"{f:.4g}", f"{n.purity:.3f}")
                             for i, (n, f) in enumerate(zip(modes.names, modes.freq_hz))),
                       caption=f"Table modes ({modes.form}; load case {statics[0].load_case if statics else 'preload'})"))
    for note in modes.notes:
        items.append(Text(note, note=True))
    return SectionContent(tuple(items))


SECTION = ReportSection("axis", "Axis", 80, render)
