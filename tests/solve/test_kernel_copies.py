"""Wheels whose contact rows are copies (the two wheels of an axle on a beam): the coupled
kernel copies their contact products too (vbisim.solve.coupled._copies), with the same
numbers as computing them."""

import inspect

import numpy as np
import pytest
from test_plain_loop import crossing

from vbisim.solve import coupled as cpl

OUTPUTS = ("q", "qd", "qdd", "wc", "load", "racc", "rstat", "w")


def setup(preset, vehicle_params, bridge_name, n_modes=None):
    return cpl.kernel_setup(*crossing(preset, vehicle_params, bridge_name, n_modes, seed=7))


#: the kernel argument's place in kernel_setup's tuple
COPIES = list(inspect.signature(cpl._coupled_kernel.py_func).parameters).index("copies")


def test_the_axles_of_a_truck_on_a_beam_are_copies_and_on_a_deck_are_not(preset, dump_params):
    args, _ = setup(preset, dump_params, "simple_beam", 12)
    assert args[COPIES - 1] is not None  # ``same``: the argument before
    np.testing.assert_array_equal(args[COPIES], [-1, 0, -1, 2, -1, 4])  # FL FR RFL RFR RRL RRR
    args, _ = setup(preset, dump_params, "umeda_steel_40m")
    assert args[COPIES] is None  # two wheel lines: no wheel shares another's rows


def test_copied_products_are_the_computed_ones(preset, dump_params):
    """The kernel run with and without the copies (``None``: every product computed) gives
    the same outputs, bit for bit."""
    runs = []
    for keep in (True, False):
        args, out = setup(preset, dump_params, "simple_beam", 12)
        if not keep:
            args = (*args[:COPIES], None, *args[COPIES + 1 :])
        cpl._coupled_kernel(*args)
        runs.append({name: out[name].copy() for name in OUTPUTS})
    assert np.ptp(runs[0]["load"]) > 1e3  # the loads vary: a real comparison
    for name in OUTPUTS:
        np.testing.assert_array_equal(runs[0][name], runs[1][name], err_msg=name)


@pytest.mark.parametrize("g_differs", [False, True])
def test_only_same_rows_are_copies(g_differs):
    same = np.array([-1, 0, -1, 2])
    g = np.array([1.0, 1.0, 2.0, 2.5 if g_differs else 2.0])
    vc = np.array([3.0, 3.0, 4.0, 4.0])
    expected = [-1, 0, -1, -1] if g_differs else [-1, 0, -1, 2]
    np.testing.assert_array_equal(cpl._copies(same, g, vc), expected)
    assert cpl._copies(np.full(3, -1), g[:3], vc[:3]) is None
