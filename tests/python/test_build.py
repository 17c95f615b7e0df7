"""The package refuses an extension that is missing or was built beside other Python files
(issue 14: a stale build must not shadow a fresh one)."""

import shutil
import subprocess
import sys
from pathlib import Path

import entrobot
from entrobot import _entrobot


def test_the_extension_carries_the_checksum_of_these_python_files():
    assert _entrobot.BUILD_ID == f"{entrobot.__version__}+{entrobot._build_id()}"


def _import_copy(tmp_path: Path, edit) -> subprocess.CompletedProcess:
    """Imports a copy of the installed package after ``edit(copy_dir)``."""
    package = tmp_path / "entrobot"
    shutil.copytree(Path(entrobot.__file__).parent, package)
    edit(package)
    return subprocess.run(
        [sys.executable, "-c", "import entrobot"],
        cwd=tmp_path,
        env={"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"},
        capture_output=True,
        text=True,
    )


def test_an_unchanged_copy_imports(tmp_path):
    r = _import_copy(tmp_path, lambda package: None)
    assert r.returncode == 0, r.stderr


def test_a_missing_extension_is_named(tmp_path):
    def drop_extension(package: Path):
        for ext in [*package.glob("_entrobot*.so"), *package.glob("_entrobot*.pyd")]:
            ext.unlink()

    r = _import_copy(tmp_path, drop_extension)
    assert r.returncode != 0
    assert "the Rust extension entrobot._entrobot is missing" in r.stderr
    assert "pip install ." in r.stderr


def test_python_files_changed_after_the_build_are_refused(tmp_path):
    def edit(package: Path):
        with open(package / "lab.py", "a") as f:
            f.write("\n# edited after the build\n")

    r = _import_copy(tmp_path, edit)
    assert r.returncode != 0
    assert "was built from other sources" in r.stderr
    assert _entrobot.BUILD_ID in r.stderr


def test_file_times_do_not_matter(tmp_path):
    def touch(package: Path):
        for p in package.rglob("*.py"):
            p.touch()

    r = _import_copy(tmp_path, touch)
    assert r.returncode == 0, r.stderr
