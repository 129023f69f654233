"""Where the installed package keeps its data, the same for a wheel and an editable install."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from nsamt_mj.errors import NsamtError


def assets_dir() -> Path:
    """The folder of the committed MJCF model and meshes (package data ``nsamt_mj.assets``).

    MuJoCo reads meshes by file name relative to the XML, so this must be a real folder: it is for a wheel
    installed into a virtual environment and for an editable install (the repository's ``assets/``); a zipped
    install is refused with a clear error rather than read half-way.
    """
    root = files("nsamt_mj.assets")
    path = Path(str(root))
    if not (path / "nsamt.xml").is_file():
        raise NsamtError(f"the packaged model is not a readable folder ({root}); install nsamt_mj unzipped")
    return path
