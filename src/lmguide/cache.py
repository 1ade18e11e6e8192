"""Where lmguide keeps what it computes once and reuses across runs (parsed unit definitions).

The folder is ``$LMGUIDE_CACHE_DIR`` when set, else the user's cache folder of the platform
(``~/.cache/lmguide`` on Linux, via platformdirs). Everything in it can be deleted at any time: it
is rebuilt on the next run. Compiled numba kernels are cached by numba itself (``NUMBA_CACHE_DIR``,
else next to the installed sources, else numba's user cache folder).
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["cache_dir"]


def cache_dir(name: str) -> str:
    """The cache sub-folder ``name`` (created if missing; its path is returned even where it cannot
    be created, and the caller then works without a cache)."""
    root = os.environ.get("LMGUIDE_CACHE_DIR")
    if not root:
        from platformdirs import user_cache_dir

        root = user_cache_dir("lmguide", appauthor=False)
    folder = Path(root) / name
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        pass
    return str(folder)
