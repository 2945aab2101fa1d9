"""The package installs into a fresh virtual environment on Debian's Python and packages
(`python3 -m venv --system-site-packages`, then `pip install --no-build-isolation --no-deps
clients/python`) and imports, with its protobuf modules generated from proto/.

The venv goes to $MENISCUS_PYTHON_VENV when set (ctest runs the other tests with it), else to a
temporary folder."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1]
INSTALL_PATIENCE_S = 240


def test_installs_into_a_fresh_venv_and_imports(tmp_path: Path) -> None:
    venv = Path(os.environ.get("MENISCUS_PYTHON_VENV", tmp_path / "venv"))
    subprocess.run([sys.executable, "-m", "venv", "--clear", "--system-site-packages", str(venv)],
                   check=True, timeout=INSTALL_PATIENCE_S)
    python = venv / "bin" / "python"
    # Offline: everything comes from the system site packages.
    env = {**os.environ, "PIP_DISABLE_PIP_VERSION_CHECK": "1", "PIP_NO_INDEX": "1",
           "PIP_NO_CACHE_DIR": "1"}
    subprocess.run([str(python), "-m", "pip", "install", "--quiet", "--no-build-isolation",
                    "--no-deps", str(PACKAGE)], check=True, env=env, timeout=INSTALL_PATIENCE_S)
    shown = subprocess.run(
        [str(python), "-c",
         "import meniscus, meniscus.v1.bus_pb2 as bus, meniscus.v1.scene_pb2 as scene;"
         "print(meniscus.__file__); print(bus.Request.DESCRIPTOR.full_name);"
         "print(meniscus.Client.__doc__.splitlines()[0])"],
        capture_output=True, text=True, check=True, cwd=tmp_path, timeout=60)
    module_file, request, doc = shown.stdout.splitlines()
    assert Path(module_file).is_relative_to(venv)
    assert request == "meniscus.v1.Request"
    assert doc == "A connection to meniscusd."
