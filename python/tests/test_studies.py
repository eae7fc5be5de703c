"""`tyrering.sweep`, `tyrering.sensitivity` and the `exact` argument against the CLI.

The CLI runs as an independent process on the same config (`--set`); its CSV is read with the
`csv` module and `float()`, which gives back the bits of a shortest round-trip decimal, so
"to the printed digits" is `==` on the full-precision columns and equality after rounding to
the CSV's digits on the rounded ones (the sweep's MAC, the sensitivity table's frequencies
and sensitivities). Small models (the ring-only variant on a coarse mesh) keep this fast.
"""

import csv
import math
import subprocess

import numpy as np
import pytest

import tyrering

COARSE = [("mesh.circumferential_elements", 60), ("mesh.axial_elements", 6)]
VARY = "tyre.inflation_pressure=2.0e5:2.4e5:2"
FRF = [
    "drive=radial@90deg,response=spindle-fz,band=60:110",
    "drive=radial@0deg,response=radial@180deg,kind=inertance,band=90:110,df=0.25,ref=1e-3",
]


def coarse_config():
    cfg = tyrering.Config.default()
    for k, v in COARSE:
        cfg.set(k, v)
    return cfg


def coarse_args():
    return [a for k, v in COARSE for a in ("--set", f"{k}={v}")]


def run_cli_csv(cli_path, tmp_path, name, *args):
    out = tmp_path / f"{name}.csv"
    flag = "--out" if args[0] == "sweep" else "--csv"
    p = subprocess.run(
        [str(cli_path), "--quiet", *args, *coarse_args(), flag, str(out)],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_sweep_equals_the_cli_csv(cli_path, tmp_path):
    header, rows = run_cli_csv(
        cli_path, tmp_path, "sweep",
        "sweep", "--variant", "ring-only", "--vary", VARY, "--count", "20",
        "--f-max", "150", "--damped", *[a for s in FRF for a in ("--frf", s)],
    )
    r = tyrering.sweep(
        coarse_config(), vary=[VARY], damped=True, frf=FRF, variant="ring-only",
        count=20, f_max=150,
    )
    assert r.columns == header
    assert len(r) == len(rows) == 2 * (len(r.nominal) + len(FRF))
    assert r.runs == 2 and r.failed == 0
    compared = 0
    for j, c in enumerate(header):
        col = r[c]
        for i, row in enumerate(rows):
            cell = row[j]
            v = col[i]
            if col.dtype == object:
                assert (v or "") == cell, (c, i, v, cell)
            elif cell == "":
                assert isinstance(v, float) and math.isnan(v), (c, i, v)
            elif c == "mac":
                assert f"{v:.4f}" == cell, (c, i, v, cell)
            elif col.dtype == np.int64:
                assert int(v) == int(cell), (c, i)
            else:
                assert float(v) == float(cell), (c, i, v, cell)
            compared += 1
    assert compared == len(header) * len(rows)
    # the FRF rows: the spec's name as label, the peak's frequency inside the band
    frf_rows = r.family == "frf"
    assert frf_rows.sum() == 2 * len(FRF)
    assert set(r.label[frf_rows]) == {f["name"] for f in r.frf}
    f = r.frequency_hz[frf_rows]
    assert np.all((f >= 60) & (f <= 110))
    # the level is 20 lg(|H| / ref)
    ref = np.tile([1.0, 1e-3], 2)
    np.testing.assert_allclose(
        r.peak_level_db[frf_rows], 20 * np.log10(r.peak_magnitude[frf_rows] / ref), rtol=1e-14
    )
    df = r.to_pandas()
    assert list(df.columns) == header and len(df) == len(rows)
    assert df["tyre.inflation_pressure"].tolist() == r["tyre.inflation_pressure"].tolist()


def test_sensitivity_table_equals_the_cli_csv(cli_path, tmp_path):
    params = ["sidewall.axial_stiffness", "treadband.density"]
    header, rows = run_cli_csv(
        cli_path, tmp_path, "sens",
        "sensitivity", "--variant", "ring-only", "--params", ",".join(params),
        "--f-max", "120", "--damped",
    )
    s = tyrering.sensitivity(
        coarse_config(), params=params, f_max=120, damped=True, variant="ring-only"
    )
    df = s.to_pandas()
    assert list(df.columns) == header
    assert len(df) == len(rows) == s.frequency.size
    digits = {
        "frequency_hz": 3,
        "sensitivity_frequency": 6,
        "damping_ratio": 5,
        "sensitivity_damping": 6,
    }
    for j, c in enumerate(header):
        for i, row in enumerate(rows):
            v, cell = df[c].iloc[i], row[j]
            if c in digits:
                assert f"{v:.{digits[c]}f}" == cell, (c, i, v, cell)
            elif c == "nominal":
                assert float(v) == float(cell), (c, i)
            else:
                assert str(v) == cell, (c, i, v, cell)
    assert s.frequency.shape == (len(s.label), 2) and s.damping.shape == s.frequency.shape
    assert list(s.parameters) == params and list(s.method) == ["eigen", "eigen"]
    # an independent check: the axial mode is the rigid ring on the axial springs,
    # f = sqrt(k_a / rho h) / 2 pi (Eq. 22), so S(axial, k_a) = 1/2 (0.49973 measured)
    axial = list(s.label).index("axial")
    assert abs(s.frequency[axial, 0] - 0.5) < 2e-3, s.frequency[axial, 0]


@pytest.mark.parametrize(
    "vary, field",
    [
        ("tyre.inflation_presure=1.8e5:2.6e5:2", "tyre.inflation_presure"),  # unknown key
        ("treadband.poisson_ratio=0.3:0.6:4", "treadband.poisson_ratio"),  # out of range
    ],
)
def test_sweep_bad_key_or_value_raises_config_error_naming_the_field(cli, vary, field):
    with pytest.raises(tyrering.ConfigError) as e:
        tyrering.sweep(vary=vary, variant="ring-only")
    assert e.value.field == field
    code, stderr = cli("sweep", "--variant", "ring-only", "--vary", vary, expect_error=True)
    assert code == 2
    assert f"error: {e.value}" in stderr


def test_bad_sweep_and_sensitivity_arguments_raise_naming_the_field():
    with pytest.raises(tyrering.InputError, match="field `band`"):
        tyrering.sweep(
            vary=VARY, frf="drive=radial@0deg,response=spindle-fz,band=9:1",
            variant="ring-only",
        )
    with pytest.raises(tyrering.InputError, match="--vary"):
        tyrering.sweep(vary="tyre.inflation_pressure=1:2:0", variant="ring-only")
    with pytest.raises(tyrering.InputError, match="--samples"):
        tyrering.sweep(vary="tyre.inflation_pressure=normal(2e5,1e4)", variant="ring-only")
    with pytest.raises(tyrering.ConfigError) as e:
        tyrering.sensitivity(params="sidewall.axial_stifness", variant="ring-only")
    assert e.value.field == "sidewall.axial_stifness"


def test_sweep_exact_argument_is_the_clis_exact(cli_path, tmp_path):
    got = {}
    for exact in ("off", "auto"):
        header, rows = run_cli_csv(
            cli_path, tmp_path, f"sweep-{exact}",
            "sweep", "--variant", "ring-only", "--vary", VARY, "--count", "20",
            "--f-max", "150", "--exact", exact,
        )
        r = tyrering.sweep(
            coarse_config(), vary=[VARY], variant="ring-only", count=20, f_max=150,
            exact=exact,
        )
        j = header.index("frequency_hz")
        cli_f = [float(row[j]) if row[j] else math.nan for row in rows]
        np.testing.assert_array_equal(r.frequency_hz, cli_f)
        got[exact] = cli_f
    # the refinement moves the reduced model's values: `exact` is not ignored
    assert got["off"] != got["auto"]
    with pytest.raises(tyrering.InputError):
        tyrering.sweep(coarse_config(), vary=[VARY], variant="ring-only", exact="maybe")


def test_exact_argument_is_the_clis_exact(cli):
    args = ("modes", "--variant", "ring-only", "--solver", "cyclic", "--count", "10")
    cfg = coarse_config()
    off = tyrering.modes(cfg, variant="ring-only", count=10, damped=False, solver="cyclic",
                         exact="off")
    js = cli(*args, *coarse_args(), "--exact", "off")
    assert off.frequency_hz.tolist() == [m["frequency_hz"] for m in js["modes"]]
    auto = tyrering.modes(cfg, variant="ring-only", count=10, damped=False, solver="cyclic")
    js = cli(*args, *coarse_args())
    assert auto.frequency_hz.tolist() == [m["frequency_hz"] for m in js["modes"]]
    # the refinement moves the reduced model's values (it is not a no-op), by little: at
    # most 3.9e-7 relative on this mesh, measured
    assert auto.frequency_hz.tolist() != off.frequency_hz.tolist()
    np.testing.assert_allclose(auto.frequency_hz, off.frequency_hz, rtol=2e-6)
    with pytest.raises(tyrering.InputError) as e:
        tyrering.modes(cfg, variant="ring-only", exact="maybe")
    assert str(e.value) == "`maybe` is not an --exact choice; use auto, on or off"
    h_off = tyrering.frf(cfg, drive="radial@0deg", variant="ring-only", fmax=50, df=5,
                         exact="off")
    assert h_off.values.shape == (1, 10)
