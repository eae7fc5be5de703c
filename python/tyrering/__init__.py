"""tyrering: the ring-based structural tyre model from Python.

The analyses of the ``tyrering`` command line, with the same names and defaults, returning
NumPy arrays::

    import tyrering
    cfg = tyrering.Config.default()              # the paper's 205/55R16 at 2.2 bar
    cfg.set("tyre.inflation_pressure", 2.0e5)    # validated as --set is
    m = tyrering.modes(cfg, variant="ring-only") # = tyrering modes --variant ring-only
    m.frequency_hz, m.damping_ratio, m.label     # arrays named as the JSON fields
    h = tyrering.frf(cfg, drive="radial@0deg", responses=["radial@180deg"])
    h.frequency_hz, h.values                     # complex FRFs over the frequency axis

Every solve runs in the Rust library with the GIL released, so threads run analyses in
parallel; :func:`study` runs many, locally or on a ``dask.distributed`` cluster;
:func:`sweep` and :func:`sensitivity` are the CLI's design studies (tracked modes over a grid
or a Monte Carlo sample, FRF peak levels; normalized sensitivities of every mode).
Errors are :class:`ConfigError` (bad config key or value, the field named),
:class:`InputError` (bad request) and :class:`SolveError` (the computation failed), each
carrying the message the CLI prints. See docs/python.md.
"""

from __future__ import annotations

import json as _json
import warnings as _warnings
from typing import Any, Dict, List, Optional, Sequence, Union

from . import _native
from ._native import (
    DEFAULT_TOML,
    Config,
    ConfigError,
    InputError,
    SolveError,
    TyreringError,
)
from ._results import FrfResult, ModeShapes, ModesResult, Report
from ._studies import SensitivityResult, SweepResult
from ._study import study

__version__ = _native.__version__

__all__ = [
    "Config",
    "ConfigError",
    "InputError",
    "SolveError",
    "TyreringError",
    "DEFAULT_TOML",
    "modes",
    "frf",
    "calibrate",
    "ring",
    "params",
    "wheel",
    "cavity",
    "study",
    "sweep",
    "sensitivity",
    "SweepResult",
    "SensitivityResult",
    "ModesResult",
    "ModeShapes",
    "FrfResult",
    "Report",
]


def _warn_implausible(cfg: Config) -> None:
    """The CLI's ``warning:`` lines for values far outside a real tyre's range."""
    for w in cfg.plausibility_warnings():
        _warnings.warn(w, UserWarning, stacklevel=3)


def modes(
    cfg: Optional[Config] = None,
    variant: str = "full",
    count: int = 80,
    damped: bool = True,
    calibrated: bool = False,
    solver: Optional[str] = None,
    shapes: bool = False,
    exact: str = "auto",
) -> ModesResult:
    """Natural frequencies and mode shapes (``tyrering modes``, Sections 3-4.1 of the paper).

    Parameters
    ----------
    cfg : Config, optional
        The model; default :meth:`Config.default` (the paper's tyre).
    variant : str
        ``full``, ``no-cavity``, ``rigid-wheel`` or ``ring-only`` (Section 4.3).
    count : int
        Number of modes to compute (the paper extracts 80); double modes count twice.
    damped : bool
        Also the complex modes: damped natural frequency and damping ratio of every mode
        (``--damped``; on by default here, as the analyses of Section 4.1 need them).
    calibrated : bool
        Calibrate the sidewall stiffness on the full model first (``--calibrated``).
    solver : str, optional
        ``auto`` (None), ``cyclic`` or ``3d`` (``--solver``).
    shapes : bool
        Compute the mode shapes in the same solve (else :meth:`ModesResult.mode_shapes`
        computes them when first asked for).
    exact : str
        ``auto``, ``on`` or ``off`` (``--exact``): refine every mode of the reduced model to
        an eigenpair of the full u-p equations (``auto``: on the cyclic path; ``on``: on the
        3-D path too; ``off``: the reduced model's values).

    Returns
    -------
    ModesResult
        Arrays named as the fields of ``--json`` (one entry per row of the mode table,
        double modes grouped).
    """
    cfg = Config.default() if cfg is None else cfg
    _warn_implausible(cfg)
    report, calibration, raw = _native.modes(
        cfg, variant, count, damped, calibrated, solver, shapes, exact
    )
    args = dict(
        variant=variant,
        count=count,
        damped=damped,
        calibrated=calibrated,
        solver=solver,
        exact=exact,
    )
    frozen = cfg.copy()  # mode_shapes() later must see this config, not a changed one
    return ModesResult(
        _json.loads(report),
        calibration=None if calibration is None else _json.loads(calibration),
        shapes=None if raw is None else ModeShapes._from_raw(raw),
        recompute=lambda: modes(frozen, shapes=True, **args),
    )


def frf(
    cfg: Optional[Config] = None,
    drive: Union[str, Sequence[str]] = "radial@0deg",
    responses: Union[str, Sequence[str], None] = None,
    fmax: float = 300.0,
    df: float = 0.5,
    kind: str = "mobility",
    variant: str = "full",
    fmin: Optional[float] = None,
    method: str = "subspace",
    modes: int = 80,
    compare_variants: bool = False,
    solver: Optional[str] = None,
    exact: str = "auto",
) -> FrfResult:
    """Steady-state harmonic responses (``tyrering frf``, Section 4.2).

    Parameters
    ----------
    cfg : Config, optional
        The model; default :meth:`Config.default`.
    drive : str or list of str
        Drive point(s) of a unit harmonic force: ``radial@0deg``, ``tangential@90deg``,
        ``axial@0deg,y=0.03``, ``rim-radial@0deg`` (``--drive``).
    responses : str or list of str, optional
        Response(s): points as for ``drive``, ``pressure@0deg``, ``spindle-fx|fy|fz|mx|my|mz``
        (``--response``); default: the drive point(s) (driving-point FRFs).
    fmax, df : float
        Highest frequency and step (Hz), as ``--fmax 300 --df 0.5``.
    kind : str
        ``receptance`` (m/N), ``mobility`` (m/(N s)) or ``inertance`` (m/(N s^2)).
    variant : str
        ``full``, ``no-cavity``, ``rigid-wheel`` or ``ring-only``.
    fmin : float, optional
        Lowest frequency (Hz); default ``df``.
    method : str
        ``subspace`` (reduced system) or ``direct`` (sparse LU at every frequency).
    modes : int
        Structural modes in the subspace (``--modes``).
    compare_variants : bool
        Also the full, rigid-wheel and no-cavity variants (``--compare-variants``), in
        :attr:`FrfResult.variants`.
    solver : str, optional
        ``auto`` (None), ``cyclic`` or ``3d``.
    exact : str
        ``auto``, ``on`` or ``off`` (``--exact``; the FRFs are subspace FRFs either way).

    Returns
    -------
    FrfResult
        ``frequency_hz`` (F,) and ``values`` (P, F) complex128, one row per
        response/drive pair, named as in the JSON (``"radial@180deg / radial@0deg"``).
    """
    cfg = Config.default() if cfg is None else cfg
    drives = [drive] if isinstance(drive, str) else list(drive)
    if responses is None:
        responses = list(drives)
    elif isinstance(responses, str):
        responses = [responses]
    else:
        responses = list(responses)
    _warn_implausible(cfg)
    report = _native.frf(
        cfg,
        drives,
        responses,
        variant,
        kind,
        fmin,
        float(fmax),
        float(df),
        method,
        modes,
        compare_variants,
        solver,
        exact,
    )
    return FrfResult(_json.loads(report))


def calibrate(
    cfg: Optional[Config] = None,
    variant: str = "full",
    solver: Optional[str] = None,
    exact: str = "auto",
) -> Report:
    """Sidewall stiffness updated until the damped axial, torsion and (1,0) frequencies match
    ``[measured_modes]`` (``tyrering calibrate``, Section 4.1).

    Returns the report (the ``--json`` fields: ``initial``, ``calibrated``,
    ``change_percent``, ``steps``, ``converged``, ...); its ``config`` attribute is the
    input config with the calibrated ``[sidewall]`` values (``--write-config``).
    ``solver`` and ``exact`` are the CLI's ``--solver`` and ``--exact``.
    """
    cfg = Config.default() if cfg is None else cfg
    _warn_implausible(cfg)
    report, calibrated = _native.calibrate(cfg, variant, solver, exact)
    r = Report(_json.loads(report), table="steps")
    r.config = calibrated
    return r


def ring(
    cfg: Optional[Config] = None, n_max: int = 10, pretension: str = "membrane"
) -> Report:
    """The analytical ring on an elastic foundation (``tyrering ring``, Section 2): natural
    frequencies of every order n (Eqs. 13-17), amplitude ratios (Eq. 18), rigid-ring modes
    (Eqs. 19-22). ``to_pandas()`` gives the table of ``orders``."""
    cfg = Config.default() if cfg is None else cfg
    _warn_implausible(cfg)
    return Report(_json.loads(_native.ring(cfg, n_max, pretension)), table="orders")


def params(cfg: Optional[Config] = None, exact: bool = False) -> Report:
    """Sidewall stiffness and damping per unit ring area from the three measured modes
    (``tyrering params``, Section 3.3: Eqs. 19, 21 (or 20 with ``exact``), 22, 25)."""
    cfg = Config.default() if cfg is None else cfg
    _warn_implausible(cfg)
    return Report(_json.loads(_native.params(cfg, exact)))


def wheel(cfg: Optional[Config] = None, count: int = 12) -> Report:
    """The steel wheel alone, clamped at the spindle (``tyrering wheel``, Section 3.1)."""
    cfg = Config.default() if cfg is None else cfg
    return Report(_json.loads(_native.wheel(cfg, count)), table="modes")


def cavity(cfg: Optional[Config] = None, count: int = 10) -> Report:
    """Modes of the air cavity with rigid walls (``tyrering cavity``, Section 3.4)."""
    cfg = Config.default() if cfg is None else cfg
    return Report(_json.loads(_native.cavity(cfg, count)), table="modes")


def sweep(
    cfg: Optional[Config] = None,
    vary: Union[str, Sequence[str]] = (),
    samples: Optional[int] = None,
    seed: int = 1,
    damped: bool = False,
    frf: Union[str, Sequence[str], None] = None,
    variant: str = "full",
    count: int = 40,
    f_max: float = 300.0,
    min_mac: float = 0.5,
    solver: Optional[str] = None,
    exact: str = "auto",
) -> SweepResult:
    """A design study (``tyrering sweep``, issue 14): the modal analysis over a grid or a
    Latin-hypercube sample of config keys, every nominal mode tracked across the runs by
    harmonic, family and MAC, and FRF peak levels per run.

    Parameters
    ----------
    cfg : Config, optional
        The nominal design; default :meth:`Config.default`.
    vary : str or list of str
        ``--vary`` arguments: ``"KEY=START:STOP:N"`` (a full-factorial grid, the last key
        fastest) or, with ``samples``, ``"KEY=normal(MEAN,SD)"`` / ``"KEY=uniform(A,B)"``.
        Keys as :meth:`Config.set` takes them.
    samples : int, optional
        Monte Carlo: the number of Latin-hypercube samples (``--samples``).
    seed : int
        Seed of the sampling (``--seed``, default 1).
    damped : bool
        Damping ratios too (``--damped``; off by default, as in the CLI).
    frf : str or list of str, optional
        ``--frf`` specs: ``"drive=radial@90deg,response=spindle-fz,band=180:260"`` with the
        optional fields ``kind``, ``df`` (0.5), ``modes`` (80), ``ref`` (1): one row per run
        and spec with the peak's ``frequency_hz``, ``peak_magnitude`` and ``peak_level_db``
        (dB re ``ref`` in the FRF's units).
    variant, count, f_max, min_mac, solver
        ``--variant`` (full), ``--count`` (40 modes per run), ``--f-max`` (300 Hz: the
        nominal modes tracked), ``--min-mac`` (0.5), ``--solver`` (auto).
    exact : str
        ``--exact``: ``"auto"`` (refined exact modes on the cyclic path), ``"on"``, ``"off"``
        (the reduced model's values), as in :func:`modes`.

    Returns
    -------
    SweepResult
        Columns named as the CLI's CSV (``result.columns``), ``to_pandas()``.

    Raises
    ------
    ConfigError
        A run's config is invalid (unknown key, value out of range): ``field`` names the key,
        before any run.
    InputError
        A bad ``vary`` or ``frf`` argument, a grid too large, a distribution without
        ``samples``.
    """
    cfg = Config.default() if cfg is None else cfg
    vary = [vary] if isinstance(vary, str) else list(vary)
    frf = [] if frf is None else ([frf] if isinstance(frf, str) else list(frf))
    _warn_implausible(cfg)
    data, columns = _native.sweep(
        cfg,
        vary,
        samples,
        seed,
        damped,
        variant,
        count,
        float(f_max),
        float(min_mac),
        frf,
        solver,
        exact,
    )
    return SweepResult(_json.loads(data), columns)


def sensitivity(
    cfg: Optional[Config] = None,
    params: Union[str, Sequence[str], None] = None,
    f_max: float = 300.0,
    damped: bool = False,
    variant: str = "full",
    method: str = "auto",
    step: float = 1e-3,
    solver: Optional[str] = None,
) -> SensitivityResult:
    """Normalized sensitivities ``(p/f) df/dp`` of every mode below ``f_max`` to every
    physical parameter (``tyrering sensitivity``, issue 14).

    Parameters
    ----------
    cfg : Config, optional
        The nominal design; default :meth:`Config.default`.
    params : str or list of str, optional
        Config keys (``--params``; a comma-separated string or a list); default every
        physical parameter the variant has.
    f_max : float
        Modes up to this frequency (Hz).
    damped : bool
        The damping ratios' sensitivities too (``--damped``).
    variant, method, step, solver
        ``--variant`` (full), ``--method`` (``auto``: eigenvalue derivatives, whole analyses
        for the pressure and N_yy; ``whole``: whole analyses for every parameter),
        ``--step`` (relative, 1e-3), ``--solver`` (auto).

    Returns
    -------
    SensitivityResult
        ``frequency`` (modes, parameters), ``to_pandas()`` the CSV's ranked table.
    """
    cfg = Config.default() if cfg is None else cfg
    if isinstance(params, str):
        params = [p for p in params.split(",") if p]
    _warn_implausible(cfg)
    try:
        data, order = _native.sensitivity(
            cfg,
            variant,
            float(f_max),
            None if params is None else list(params),
            damped,
            method,
            float(step),
            solver,
        )
    except InputError as e:
        # a key that is no parameter of the table is a ConfigError naming it, as a bad key
        # is in Config.set (the CLI's message; exit code 2 there)
        message = str(e)
        if message.startswith("--params ") and (
            "no such config key" in message or "not a physical parameter" in message
        ):
            err = ConfigError(message)
            err.field = message[len("--params ") :].split(":", 1)[0]
            raise err from None
        raise
    return SensitivityResult(_json.loads(data), order)
