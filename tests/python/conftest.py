import os
import pathlib
import shutil
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
VECTORS = REPO / "tests" / "vectors"


@pytest.fixture(scope="session")
def vectors() -> pathlib.Path:
    assert VECTORS.is_dir(), f"reference vectors not found at {VECTORS}"
    return VECTORS


def entrobot_binary() -> str | None:
    env = os.environ.get("ENTROBOT_BIN")
    if env:
        return env
    for d in [os.environ.get("CARGO_TARGET_DIR"), str(REPO / "target")]:
        if not d:
            continue
        for profile in ("release", "debug"):
            p = pathlib.Path(d) / profile / "entrobot"
            if p.is_file():
                return str(p)
    return shutil.which("entrobot")


@pytest.fixture(scope="session")
def learning_csv(tmp_path_factory) -> pathlib.Path:
    exe = entrobot_binary()
    if exe is None:
        pytest.fail("no entrobot binary: set ENTROBOT_BIN or run cargo build -p entrobot-cli")
    out = tmp_path_factory.mktemp("reproduce")
    subprocess.run([exe, "reproduce", "--runs", "1", "--seed", "7", "--out", str(out)],
                   check=True, capture_output=True)
    return out / "learning.csv"
