"""Package data: the MJCF model ``nsamt.xml`` and its tooth meshes, exactly as ``nsamt-mj model`` generates them
from the default parameters (installed as ``nsamt_mj.assets``; read through :func:`nsamt_mj.resources.assets_dir`)."""
