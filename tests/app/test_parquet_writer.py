"""timeseries.parquet is written a row group at a time, with pyarrow alone (no pandas)."""

import subprocess
import sys
import textwrap

import numpy as np
import pyarrow.parquet as pq
import pytest

from validate import outputs
from vbisim.result import SimulationResult


def small_result(n=1000, n_w=2, n_dof=3):
    rng = np.random.default_rng(0)
    return SimulationResult(
        t_s=np.arange(n) * 1e-3,
        x_m=np.linspace(-5.0, 30.0, n),
        speed_m_s=20.0,
        dof_names=tuple(f"d{i}" for i in range(n_dof)),
        q=rng.standard_normal((n, n_dof)),
        qd=rng.standard_normal((n, n_dof)),
        qdd=rng.standard_normal((n, n_dof)),
        wheel_ids=("L", "R")[:n_w],
        wheel_sides=("left", "right")[:n_w],
        wheel_offset_m=np.zeros(n_w),
        wheel_y_m=np.array([0.9, -0.9])[:n_w],
        static_load_N=np.full(n_w, 1e4),
        wheel_load_N=1e4 + rng.standard_normal((n, n_w)),
        road_m=rng.standard_normal((n, n_w)),
        contact_m=rng.standard_normal((n, n_w)),
        run_m=25.0,
        response_ids=("G1",),
        response_w_m=rng.standard_normal((n, 1)),
        static_response_w_m=rng.standard_normal((n, 1)),
    )


@pytest.mark.parametrize("dtype", ["float64", "float32"])
def test_row_groups_hold_the_same_table(tmp_path, monkeypatch, dtype):
    monkeypatch.setattr(outputs, "ROW_GROUP", 300)
    res = small_result()
    assert outputs.write_timeseries(res, tmp_path, dtype) == tmp_path / "timeseries.parquet"
    f = pq.ParquetFile(tmp_path / "timeseries.parquet")
    assert f.metadata.num_row_groups == 4  # 300 + 300 + 300 + 100 rows
    table = f.read()
    want = res.columns(dtype)
    assert table.column_names == list(want)
    for name, values in want.items():
        got = table.column(name).to_numpy()
        assert got.dtype == values.dtype
        np.testing.assert_array_equal(got, values)
    assert not list(tmp_path.glob(".*tmp*"))  # nothing half-written left behind


def test_writing_imports_no_pandas(tmp_path):
    code = textwrap.dedent(
        f"""
        import sys
        sys.path.insert(0, {str(__import__("pathlib").Path(__file__).parent)!r})
        from test_parquet_writer import small_result
        from validate.outputs import write_summary, write_timeseries
        write_timeseries(small_result(), {str(tmp_path)!r})
        write_summary({str(tmp_path)!r}, {{"a": 1.0}})
        assert "pandas" not in sys.modules, "pandas imported"
        """
    )
    subprocess.run([sys.executable, "-c", code], check=True)


_POOL_SCRIPT = """
import sys
import validate.app

def report():
    import os
    import pyarrow as pa

    print(os.environ.get("ARROW_DEFAULT_MEMORY_POOL"), pa.default_memory_pool().backend_name)

validate.app.main = report
sys.argv = ["validate"]
from validate.__main__ import main
main()
"""


@pytest.mark.parametrize(("user", "pool"), [(None, "system"), ("mimalloc", "mimalloc")])
def test_the_app_gives_pyarrow_the_system_allocator_unless_the_user_chose(user, pool):
    import os

    env = {k: v for k, v in os.environ.items() if k != "ARROW_DEFAULT_MEMORY_POOL"}
    if user:
        env["ARROW_DEFAULT_MEMORY_POOL"] = user
    out = subprocess.run(
        [sys.executable, "-c", _POOL_SCRIPT], capture_output=True, text=True, timeout=120, env=env
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [pool, pool]
