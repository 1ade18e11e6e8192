"""Mode shapes as UFF dataset 55 (data at nodes, normal-mode analysis), through pyuff.

One dataset per mode: frequency [Hz], viscous damping ratio, and the real shape (three translations per
node; an axis not measured is 0). Nodes are numbered as for the FRFs (:func:`.uff.channel_nodes`); the
point names are kept in the second ID line as ``points: c1=1 c2=2 ...`` so that a file lmguide wrote
reads back with its channel names. The dataset's records are E13.5 (six significant digits): the
frequency and damping ratio are also written in full in the fourth ID line (``freq_hz=... zeta=...``)
and read from there, so that they round-trip exactly; the shapes keep six digits.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ...errors import DataError
from ...files import atomic_output
from .uff import channel_nodes, dataset_count_id, read_uff_sets

__all__ = ["write_modes_uff", "read_modes_uff"]


def write_modes_uff(modes, path, *, force: bool = False, field: str = "output") -> Path:
    """Write the real mode shapes of :class:`~.ema.ModalParameters` as UFF 55 datasets."""
    import pyuff

    nodes = channel_nodes(modes.channels)
    node_ids = sorted({n for _, n, _ in nodes})
    names = {}
    for ch, (ent, n, _) in zip(modes.channels, nodes):
        names[n] = ch.rsplit("_", 1)[0] if ent == "NONE" else ent
    points = "points: " + " ".join(f"{names[n]}={n}" for n in node_ids)
    phi = modes.real_shapes()
    sets = []
    for k in range(phi.shape[1]):
        r = np.zeros((3, len(node_ids)))
        for i, (_, n, d) in enumerate(nodes):
            if d in (1, 2, 3):
                r[d - 1, node_ids.index(n)] = phi[i, k]
        d = pyuff.prepare_55(model_type=1, analysis_type=2, data_ch=2, spec_data_type=12, data_type=2,
                             n_data_per_node=3, r1=r[0], r2=r[1], r3=r[2], load_case=1, mode_n=k + 1,
                             freq=float(modes.freq_hz[k]), modal_m=0.0, modal_damp_vis=float(modes.damping_ratio[k]),
                             modal_damp_his=0.0, node_nums=np.array(node_ids), id1=f"lmguide mode {k + 1}",
                             id2=points[:80], id3=dataset_count_id(k + 1, phi.shape[1]),
                             id4=f"freq_hz={float(modes.freq_hz[k])!r} zeta={float(modes.damping_ratio[k])!r}",
                             return_full_dict=True)
        sets.append({key: v for key, v in d.items() if v is not None})
    with atomic_output(path, force, field) as tmp:
        pyuff.UFF(str(tmp)).write_sets(sets, "add")
    return Path(path)


def read_modes_uff(path) -> list[dict]:
    """Modes from UFF 55: ``[{"freq_hz", "damping_ratio", "shape": {channel: value}}, ...]``."""
    sets = [d for d in read_uff_sets(path) if d.get("type") == 55]
    if not sets:
        raise DataError(f"{Path(path).name} holds no mode shapes (dataset 55)", "uff")
    out = []
    for d in sets:
        names = dict((int(n), p) for p, n in re.findall(r"(\S+)=(\d+)", str(d.get("id2", ""))))
        shape = {}
        for j, n in enumerate(np.asarray(d["node_nums"], dtype=int)):
            point = names.get(int(n), str(int(n)))
            for axis, key in zip("xyz", ("r1", "r2", "r3")):
                if key in d:
                    shape[f"{point}_{axis}"] = float(np.real(d[key][j]))
        freq, zeta = float(d.get("freq", np.nan)), float(d.get("modal_damp_vis", np.nan))
        exact = re.search(r"freq_hz=(\S+) zeta=(\S+)", str(d.get("id4", "")))
        if exact:  # the full-precision values lmguide writes next to the six-digit header
            f_id, z_id = float(exact.group(1)), float(exact.group(2))
            if abs(f_id - freq) <= 1e-5 * abs(freq) and abs(z_id - zeta) <= 1e-5 * abs(zeta) + 1e-12:
                freq, zeta = f_id, z_id
        out.append({"freq_hz": freq, "damping_ratio": zeta, "shape": shape})
    return out
