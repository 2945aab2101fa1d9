"""Builds the package with its protobuf modules generated from the repository's proto/.

The .proto files stay the one schema source: `build_py` runs protoc (Debian's, or $PROTOC) on
../../proto/meniscus/v1/*.proto (or $MENISCUS_PROTO_DIR) and writes meniscus/v1/*_pb2.py, with
.pyi stubs for type checkers, into the build, never into the source tree. pip builds in the
source tree, so a plain `pip install clients/python` from a checkout finds proto/.
"""

import os
import shutil
import subprocess
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


def proto_root() -> Path:
    root = Path(os.environ.get("MENISCUS_PROTO_DIR", HERE.parent.parent / "proto")).resolve()
    if not (root / "meniscus" / "v1").is_dir():
        raise SystemExit(f"meniscus: no meniscus/v1/*.proto under {root} (set MENISCUS_PROTO_DIR)")
    return root


def protoc() -> str:
    found = os.environ.get("PROTOC") or shutil.which("protoc")
    if not found:
        raise SystemExit("meniscus: protoc not found (apt-get install protobuf-compiler, "
                         "or set PROTOC)")
    return found


class BuildPyWithProtos(build_py):
    """build_py, then the meniscus.v1 protobuf modules beside the package's own."""

    def run(self) -> None:
        # A clean package folder each time: a module removed from src/ or proto/ leaves nothing.
        shutil.rmtree(Path(self.build_lib) / "meniscus", ignore_errors=True)
        super().run()
        root = proto_root()
        protos = sorted(str(p) for p in (root / "meniscus" / "v1").glob("*.proto"))
        out = Path(self.build_lib)
        subprocess.run([protoc(), f"-I{root}", f"--python_out={out}", f"--pyi_out={out}", *protos],
                       check=True)
        (out / "meniscus" / "v1" / "__init__.py").write_text(
            '"""meniscus.v1 protobuf modules, generated from proto/meniscus/v1 by protoc."""\n')


setup(cmdclass={"build_py": BuildPyWithProtos})
