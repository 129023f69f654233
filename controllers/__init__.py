"""The controllers of the shift: installed as ``nsamt_mj.controllers`` (the folder keeps the project's layout).

Import them from there (``from nsamt_mj.controllers.eso import ExtendedStateObserver``); a top-level ``controllers``
would collide with an unrelated distribution of that name and would be a second copy of these modules.
"""

if __name__ != "nsamt_mj.controllers":
    raise ImportError(
        f"this folder is the package nsamt_mj.controllers, imported here as {__name__!r}; "
        "install the project (pip install .) and import nsamt_mj.controllers"
    )
