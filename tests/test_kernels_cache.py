"""The generated unrolled kernels: never committed, written on first use into a
per-user cache under a name that hashes the generator output and the numba version, reused,
rewritten when stale, safe for parallel writers, usable from a read-only cache, and the results
bitwise those of the generic loop."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from subdiv import _kernels

ROOT = Path(__file__).resolve().parents[1]

needs_numba = pytest.mark.skipif(not _kernels.HAVE_NUMBA, reason="numba not installed or SUBDIV_NO_NUMBA set")


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty SUBDIV_CACHE_DIR and a private temporary directory for the fallback."""
    folder = tmp_path / "cache"
    monkeypatch.setenv("SUBDIV_CACHE_DIR", str(folder))
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    monkeypatch.setattr("tempfile.tempdir", str(tmp))
    return folder


def _env(**extra: str) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("SUBDIV_NO_NUMBA", None)
    env.update(extra)
    return env


def test_generated_module_is_not_in_the_source_tree():
    assert not (Path(_kernels.__file__).with_name("_kernels_unrolled.py")).exists()
    tracked = subprocess.run(["git", "ls-files", "src/subdiv"], cwd=ROOT, capture_output=True, text=True)
    if tracked.returncode == 0:
        assert "_kernels_unrolled" not in tracked.stdout


def test_cache_directory_order(monkeypatch, tmp_path):
    monkeypatch.delenv("SUBDIV_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert _kernels.cache_dirs()[0] == tmp_path / "xdg" / "subdiv"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert _kernels.cache_dirs()[0] == Path.home() / ".cache" / "subdiv"
    monkeypatch.setenv("SUBDIV_CACHE_DIR", str(tmp_path / "mine"))
    first, fallback = _kernels.cache_dirs()
    assert first == tmp_path / "mine" and fallback.parent == Path(__import__("tempfile").gettempdir())


def test_file_is_written_once_then_reused(cache, monkeypatch):
    path = _kernels.unrolled_path("0.0-test")
    assert path.parent == cache and path.read_text() == _kernels.unrolled_source()
    assert path.name.startswith(_kernels.UNROLLED_STEM + "_") and path.suffix == ".py"

    def no_write(*args):
        raise AssertionError("a valid generated file was rewritten")

    monkeypatch.setattr(_kernels, "_write_atomically", no_write)
    assert _kernels.unrolled_path("0.0-test") == path
    assert [p.name for p in cache.iterdir()] == [path.name]  # no temporary files left


def test_name_changes_with_the_generator_and_numba(cache, monkeypatch):
    base = _kernels.unrolled_path("0.0-test")
    assert _kernels.unrolled_path("0.0-other").name != base.name
    original = _kernels.unrolled_source
    monkeypatch.setattr(_kernels, "unrolled_source", lambda: original() + "# changed generator\n")
    changed = _kernels.unrolled_path("0.0-test")
    assert changed.name != base.name and changed.read_text().endswith("# changed generator\n")
    assert base.read_text() == original()  # the old file is left alone (another version may use it)


def test_damaged_file_is_rewritten(cache):
    path = _kernels.unrolled_path("0.0-test")
    path.write_text(path.read_text()[:100])
    assert _kernels.unrolled_path("0.0-test") == path
    assert path.read_text() == _kernels.unrolled_source()


def test_read_only_cache_holding_the_file_is_used(cache, monkeypatch):
    path = _kernels.unrolled_path("0.0-test")
    cache.chmod(0o555)
    try:
        monkeypatch.setattr(
            _kernels, "_write_atomically", lambda *a: (_ for _ in ()).throw(PermissionError("ro"))
        )
        assert _kernels.unrolled_path("0.0-test") == path
    finally:
        cache.chmod(0o755)


def test_unwritable_cache_falls_back_to_a_private_temporary_directory(cache, tmp_path):
    cache.parent.mkdir(exist_ok=True)
    cache.write_text("a file, so no directory can be made here")  # unwritable even for root
    path = _kernels.unrolled_path("0.0-test")
    assert path.parent == tmp_path / "tmp" / f"subdiv-{os.getuid()}"
    assert path.read_text() == _kernels.unrolled_source()
    assert not path.parent.stat().st_mode & 0o077


def test_shared_temporary_directory_is_not_trusted(cache, tmp_path):
    cache.parent.mkdir(exist_ok=True)
    cache.write_text("not a directory")
    shared = tmp_path / "tmp" / f"subdiv-{os.getuid()}"
    shared.mkdir()
    shared.chmod(0o777)  # anyone could have planted code here
    with pytest.raises(OSError, match="no writable cache directory"):
        _kernels.unrolled_path("0.0-test")


def test_parallel_writers_leave_one_complete_file(tmp_path):
    folder = tmp_path / "cache"
    code = "from subdiv import _kernels; print(_kernels.unrolled_path('0.0-test'))"
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code],
            env=_env(SUBDIV_CACHE_DIR=str(folder), SUBDIV_NO_NUMBA="1"),
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(6)
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1][-500:] for o in outs]
    paths = {o[0].strip() for o in outs}
    assert len(paths) == 1
    path = Path(paths.pop())
    assert sorted(p.name for p in folder.iterdir()) == [path.name]
    assert path.read_text() == _kernels.unrolled_source()


@needs_numba
def test_kernels_in_use_come_from_the_cache_and_numba_caches_them(tmp_path):
    """A fresh process writes the module into a fresh cache and compiles; the next one loads
    numba's cached machine code (cache hits) from beside the generated file; same bits."""
    env = _env(SUBDIV_CACHE_DIR=str(tmp_path / "cache"))
    env.pop("NUMBA_CACHE_DIR", None)
    code = (
        "import numpy as np, sys; from subdiv import _kernels as k; "
        "x = np.random.default_rng(3).standard_normal(5000); "
        "out = k.full_step_float(x, [1/27, 4/27, 10/27, 16/27, 19/27, 16/27, 10/27, 4/27, 1/27], 3, threads=1); "
        "kern = k._UNROLLED[3, 3]; "
        "print(sys.modules[kern.__module__].__file__); print(len(kern.stats.cache_hits)); "
        "sys.stdout.flush(); sys.stdout.buffer.write(out.tobytes())"
    )
    runs = [
        subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, check=True)
        for _ in range(2)
    ]
    first, second = (r.stdout.split(b"\n", 2) for r in runs)
    assert first[0] == second[0] and Path(first[0].decode()).parent == tmp_path / "cache"
    assert int(first[1]) == 0 and int(second[1]) >= 1
    assert first[2] == second[2]
    assert any(p.suffix == ".nbi" for p in (tmp_path / "cache" / "__pycache__").iterdir())


@needs_numba
def test_unrolled_interior_gives_the_bits_of_the_generic_loop():
    rng = np.random.default_rng(11)
    for (arity, n_j), kern in sorted(_kernels._UNROLLED.items()):
        phases = rng.standard_normal((arity, n_j))
        x = rng.standard_normal(300)
        a, b = np.zeros((300 + n_j, arity)), np.zeros((300 + n_j, arity))
        kern(x, phases, a, n_j - 1, 300)
        _kernels._interior_1d(x, phases, b, n_j - 1, 300)
        assert a.tobytes() == b.tobytes(), (arity, n_j)


def test_no_numba_path_writes_nothing(tmp_path):
    code = (
        "import numpy as np; from subdiv.families import bspline; from subdiv.refine import Sequence, refine; "
        "refine(bspline(3), Sequence(np.ones(2000), 0), 2)"
    )
    subprocess.run(
        [sys.executable, "-c", code],
        check=True,
        env=_env(SUBDIV_NO_NUMBA="1", SUBDIV_CACHE_DIR=str(tmp_path / "cache")),
    )
    assert not (tmp_path / "cache").exists()
