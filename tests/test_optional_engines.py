"""A broken optional engine skips its own tests and nothing else (issue 10, "The test suite
runs anywhere"): OpenSeesPy without Debian's BLAS/LAPACK raises RuntimeError on import."""

import subprocess
import sys
import textwrap


def test_engine_raising_runtimeerror_skips_only_its_module(tmp_path):
    (tmp_path / "brokenengine.py").write_text(
        'raise RuntimeError("Failed to load libblas.so.3: cannot open shared object file")\n'
    )
    (tmp_path / "test_uses_engine.py").write_text(
        textwrap.dedent(
            """
            from optional_engines import optional_import
            eng = optional_import("brokenengine", reason="the engine needs BLAS")

            def test_engine():
                assert eng is not None
            """
        )
    )
    (tmp_path / "test_other.py").write_text("def test_other():\n    assert True\n")
    tests_dir = str(__import__("pathlib").Path(__file__).resolve().parent)
    proc = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider", str(tmp_path)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={**__import__("os").environ, "PYTHONPATH": f"{tests_dir}:{tmp_path}"},
        timeout=120,
    )
    out = proc.stdout
    assert proc.returncode == 0, out + proc.stderr
    assert "1 passed, 1 skipped" in out
    assert "the engine needs BLAS (RuntimeError: Failed to load libblas.so.3" in out
