"""Figures of the parametric study (validate.cases.parametric.plots) on a synthetic study.

No simulation: a small table with the study's columns (both trucks, one road, both spans,
two speeds, two seeds, each bridge run with its rigid twin) and PSD files written to tmp_path.
"""

import re

import numpy as np
import pandas as pd
import pytest

from validate.cases.parametric import plot_common, plot_psd, plots

WHEELS = {
    "tno_7dof": ("FL", "FR", "RL", "RR"),
    "dump_8dof": ("FL", "FR", "RFL", "RFR", "RRL", "RRR"),
}
SPANS = {"pc_18m": (18.8, 3, 4.69, 6.65), "umeda_steel_40m": (40.4, 4, 2.34, 3.89)}
BOUNCE_HZ = {"tno_7dof": 1.92, "dump_8dof": 3.37}
#: File-name patterns of the figure families (the paper's numbers; 8-DOF PSDs as extras).
FAMILIES = {
    "Fig. 14": r"fig14_",
    "Figs. 15-18": r"fig1[5-8]_",
    "Figs. 19-20": r"fig(19|20)_",
    "Fig. 21": r"fig21_",
    "Figs. 22-23": r"fig2[23]_",
    "Figs. 24-29 (7 DOF)": r"fig2[4-9]_psd_tno_7dof",
    "Figs. 24-29 (8 DOF extra)": r"fig24-29x_psd_dump_8dof",
}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _save_psds(path, spectra):
    """A ``psd.parquet`` file (validate.outputs.write_psds's layout) of ``{channel: (f, psd)}``."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    path.parent.mkdir(parents=True, exist_ok=True)
    columns = {"channel": [], "f_hz": [], "psd": []}
    for ch, (f, psd) in spectra.items():
        columns["channel"] += [ch] * len(f)
        columns["f_hz"] += list(np.asarray(f, np.float32))
        columns["psd"] += list(np.asarray(psd, np.float32))
    pq.write_table(pa.table(columns), path)


def _write_psd(path, channels, peak_hz, rng):
    f = np.linspace(0.0, 30.0, 601)
    spectra = {}
    for ch in channels:
        psd = 1.0 / (1.0 + ((f - peak_hz) / 0.4) ** 2) * (1.0 + 0.1 * rng.random()) + 1e-6
        spectra[ch] = (f, psd)
    _save_psds(path, spectra)


def synthetic_study(tmp_path, speeds=(30.0, 50.0), seeds=(1, 2), road="scr", trucks=tuple(WHEELS)):
    rng = np.random.default_rng(8)
    rows, psd_files = [], {}
    for truck in trucks:
        wheels = WHEELS[truck]
        for span, (run_m, n_girders, f1, f2) in SPANS.items():
            for speed in speeds:
                for seed in seeds:
                    for surface in ("bridge", "rigid"):
                        key = f"{truck}_{span}_v{speed:g}_s{seed}-{surface[0].upper()}"
                        row = {
                            "key": key,
                            "variant": truck[:1],
                            "speed_kmh": speed,
                            "seed": seed,
                            "vehicle": truck,
                            "road": road,
                            "surface": surface,
                            "bridge": span if surface == "bridge" else "rigid",
                            "span": span,
                            "run_m": run_m,
                            "vehicle_freq_hz.bounce": BOUNCE_HZ[truck],
                            "domfreq_hz.bounce": BOUNCE_HZ[truck] + 0.3 * rng.standard_normal(),
                        }
                        for w in wheels:
                            row[f"rms_kN.{w}"] = 0.01 * speed * (1 + 0.2 * rng.random())
                            row[f"domfreq_hz.{w}"] = BOUNCE_HZ[truck] + 0.5 * rng.standard_normal()
                        channels = [f"P_{w}" for w in wheels]
                        if surface == "bridge":
                            girders = [f"G{k}" for k in range(1, n_girders + 1)]
                            for g in girders:
                                row[f"dif.{g}"] = 1.0 + 0.001 * speed * rng.random()
                                row[f"domfreq_hz.{g}"] = f1 + 0.5 * rng.standard_normal()
                            row["dif_external.mean"] = row["dif.G1"]
                            row["dif_internal.mean"] = row["dif.G2"]
                            row["bridge_freq_hz.1"], row["bridge_freq_hz.2"] = f1, f2
                            channels += [f"w_{g}" for g in girders]
                        path = tmp_path / "sims" / key / "psd.parquet"
                        _write_psd(path, channels, BOUNCE_HZ[truck], rng)
                        psd_files[key] = path
                        rows.append(row)
    return pd.DataFrame(rows), psd_files


def _families_written(paths):
    names = [p.name for p in paths]
    return {fam: [n for n in names if re.match(pat, n)] for fam, pat in FAMILIES.items()}


def _assert_pngs(paths, plot_dir):
    assert paths and len(set(paths)) == len(paths)
    for p in paths:
        assert p.parent == plot_dir and p.exists(), p
        head = p.read_bytes()[:8]
        assert head == PNG_SIGNATURE, f"{p.name} is not a PNG"
        assert p.stat().st_size > 10_000, f"{p.name} is nearly empty"


def test_every_family_is_drawn(tmp_path):
    table, psd_files = synthetic_study(tmp_path)
    plot_dir = tmp_path / "plots"
    paths = plots.study_plots(table, psd_files, plot_dir)
    _assert_pngs(paths, plot_dir)
    written = _families_written(paths)
    assert all(written.values()), {fam: n for fam, n in written.items() if not n}
    # every figure name belongs to a family, and the PSD figures are the speeds present
    assert sum(len(v) for v in written.values()) == len(paths)
    assert sorted(written["Figs. 24-29 (7 DOF)"]) == [
        "fig24_psd_tno_7dof_scr_v30.png",
        "fig26_psd_tno_7dof_scr_v50.png",
    ]
    assert sorted(p.name for p in plot_dir.glob("*.png")) == sorted(p.name for p in paths)


def test_table_without_rigid_rows_gives_the_other_families(tmp_path):
    # one truck keeps this second drawing pass short; its families are all those but Fig. 14
    table, psd_files = synthetic_study(tmp_path, speeds=(30.0,), seeds=(1,), trucks=("tno_7dof",))
    bridge_only = table[table["surface"] == "bridge"]
    paths = plots.study_plots(bridge_only, psd_files, tmp_path / "plots")
    _assert_pngs(paths, tmp_path / "plots")
    written = _families_written(paths)
    expected = set(FAMILIES) - {"Fig. 14", "Figs. 24-29 (8 DOF extra)"}
    assert {fam for fam, names in written.items() if names} == expected


def test_missing_label_column_is_named(tmp_path):
    table, psd_files = synthetic_study(tmp_path, speeds=(30.0,), seeds=(1,))
    with pytest.raises(ValueError, match=r"label column\(s\) \['surface'\]"):
        plots.study_plots(table.drop(columns="surface"), psd_files, tmp_path / "plots")


def test_pairs_join_each_bridge_run_with_its_own_rigid_twin(tmp_path):
    table, _ = synthetic_study(tmp_path)
    joined = plot_common.pairs(table)
    assert len(joined) == (table["surface"] == "bridge").sum()
    assert (joined["key_b"].str[:-2] == joined["key_r"].str[:-2]).all()


def test_axle_sides_of_the_tandem():
    sides = plots.axle_sides(WHEELS["dump_8dof"])
    assert sides == {
        ("front", "left"): ["FL"],
        ("front", "right"): ["FR"],
        ("rear", "left"): ["RFL", "RRL"],
        ("rear", "right"): ["RFR", "RRR"],
    }
    assert plots.axle_sides(WHEELS["tno_7dof"])[("rear", "right")] == ["RR"]


def test_by_speed_mean_and_seed_range():
    v, mean, lo, hi = plot_common.by_speed([30, 30, 50, 50, 50], [1.0, 3.0, 2.0, 4.0, np.nan])
    np.testing.assert_array_equal(v, [30, 50])
    np.testing.assert_allclose(mean, [2.0, 3.0])
    np.testing.assert_allclose(lo, [1.0, 2.0])
    np.testing.assert_allclose(hi, [3.0, 4.0])


def test_mean_psd_over_channels_then_seeds(tmp_path):
    f = np.linspace(0.0, 30.0, 301)
    a, b = tmp_path / "a.parquet", tmp_path / "b.parquet"
    _save_psds(
        a,
        {
            "P_FL": (f, np.full_like(f, 1.0)),
            "P_FR": (f, np.full_like(f, 3.0)),
            "w_G1": (f, np.full_like(f, 9.0)),
        },
    )
    g = np.linspace(0.0, 30.0, 97)  # another grid: interpolated onto the first run's
    _save_psds(b, {"P_FL": (g, 5.0 + g), "P_FR": (g, 7.0 + g)})
    psds = plot_psd.mean_psds(["a", "b", "absent"], {"a": a, "b": b})
    freq, mean, lo, hi, n_ch, n_runs = psds["P_"]
    assert freq.max() <= plot_common.PSD_FMAX_HZ and freq.max() > plot_common.PSD_FMAX_HZ - 0.2
    np.testing.assert_allclose(lo, 2.0)
    np.testing.assert_allclose(hi, 6.0 + freq, rtol=1e-6)
    np.testing.assert_allclose(mean, 4.0 + freq / 2, rtol=1e-6)
    assert (n_ch, n_runs) == (2, 2)
    assert psds["w_"][4:] == (1, 1)  # the girder channel of run a only
    assert plot_psd.mean_psds(["b"], {"b": b})["w_"] is None


def test_psd_panel_shows_six_decades_below_the_top(tmp_path):
    from matplotlib.figure import Figure

    f = np.linspace(0.0, 30.0, 301)
    psd = 1e2 * np.exp(-f)  # spans 13 decades
    ax = Figure().subplots()
    plot_psd.psd_panel(ax, (f, psd, psd, 2 * psd, 1, 1), "C0", "PSD", "wheels", [])
    top = 2 * psd[1]  # highest plotted value above 0 Hz (the band's upper edge)
    assert ax.get_ylim() == pytest.approx((top * 1e-6, top * 2.0))
    assert ax.get_xlim() == (0.0, plot_common.PSD_FMAX_HZ)
