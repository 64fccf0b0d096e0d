"""The ModalBridge interface the coupled solver relies on."""

import numpy as np
import pytest
from bridge_helpers import small_girder_params

from vbisim.bridge import ModalBridge, build_bridge
from vbisim.bridge.plots import plot_mode_shapes


@pytest.fixture(scope="module")
def small_bridge():
    return build_bridge(small_girder_params(), use_cache=False)


def test_build_bridge_dispatch():
    assert build_bridge({"model": "rigid"}) is None
    with pytest.raises(ValueError, match="model must be one of"):
        build_bridge({"model": "arch"})
    with pytest.raises(ValueError, match="mapping"):
        build_bridge([("model", "rigid")])
    assert isinstance(build_bridge(small_girder_params()), ModalBridge)


def test_modal_load_shapes_zero_off_span_and_bilinear_in_x(small_bridge):
    b = small_bridge
    x = np.linspace(-2.0, b.span_m + 2.0, 1001)
    values = b.modal_load(x, 0.3)
    assert values.shape == (1001, b.n_modes) and np.all(np.isfinite(values))
    off = (x < 0) | (x > b.span_m)
    assert np.all(values[off] == 0.0)
    assert np.all(b.modal_load_slope(x, 0.3)[off] == 0.0)
    assert b.modal_load(5.0, 0.3).shape == (1, b.n_modes)  # scalar x is accepted
    # within an element the field is linear in x: the slope is its exact derivative
    nodes = b.field.x_nodes
    xa = 0.5 * (nodes[2] + nodes[3])
    h = 1e-3
    fd = (b.modal_load([xa + h], 0.3) - b.modal_load([xa - h], 0.3)) / (2 * h)
    assert b.modal_load_slope([xa], 0.3) == pytest.approx(fd, rel=1e-9, abs=1e-15)
    # at an element boundary the slope is that of the element ahead
    ahead = (b.modal_load([nodes[3] + h], 0.3) - b.modal_load([nodes[3]], 0.3)) / h
    assert b.modal_load_slope([nodes[3]], 0.3) == pytest.approx(ahead, rel=1e-9, abs=1e-15)
    # values are continuous across element boundaries
    assert b.modal_load([nodes[3] - 1e-12], 0.3) == pytest.approx(
        b.modal_load([nodes[3] + 1e-12], 0.3), abs=1e-12
    )


def test_points_off_the_deck_are_rejected(small_bridge):
    lo, hi = small_bridge.deck_y_range_m
    small_bridge.modal_load([1.0], hi)  # the deck edge itself is on the deck
    with pytest.raises(ValueError, match="off the deck"):
        small_bridge.modal_load([1.0], hi + 0.01)


def test_girder_outputs_are_consistent_with_the_field(small_bridge):
    b = small_bridge
    mid = b.girder_midspan_modes()
    assert mid.shape == (3, b.n_modes)
    for g, y in enumerate(b.girder_y_m):
        assert mid[g] == pytest.approx(b.modal_load([b.span_m / 2], y)[0], abs=1e-15)
    assert np.all(np.diff(b.girder_y_m) < 0)  # G1 is the leftmost (largest y)
    assert b.support_ids[:3] == ("G1_start", "G2_start", "G3_start")


def test_frequencies_mode_types_and_table(small_bridge):
    assert small_bridge.freq_hz.shape == (small_bridge.n_modes,)
    assert np.all(np.isfinite(small_bridge.freq_hz)) and np.all(np.diff(small_bridge.freq_hz) >= 0)
    assert len(small_bridge.mode_types) == small_bridge.n_modes
    kinds = {"bending", "torsion", "plate", "lateral", "longitudinal"}
    assert set(small_bridge.mode_types) <= kinds
    table = small_bridge.mode_table()
    assert table[0]["mode"] == 1 and table[0]["type"] == small_bridge.mode_types[0]


def test_wheel_path_of_1e5_points_and_30_modes(umeda_params):
    bridge = build_bridge(umeda_params)
    x = np.linspace(-5.0, 45.0, 100_000)
    values = bridge.modal_load(x, 0.9)
    assert values.shape == (100_000, 30) and np.all(np.isfinite(values))


@pytest.mark.parametrize("style", ["contour", "girders"])
def test_mode_shape_plots(small_bridge, style):
    fig = plot_mode_shapes(small_bridge, modes=4, style=style)
    assert sum(ax.get_visible() for ax in fig.axes if ax.get_label() != "<colorbar>") >= 4
    beam = build_bridge(
        {"model": "simple_beam", "span_m": 10.0, "EI_Nm2": 1e9, "mass_per_m_kg": 1e3,
         "damping_ratio": 0.0, "n_modes": 3}
    )  # fmt: skip
    assert len(plot_mode_shapes(beam, modes=[1, 3]).axes) == 2
