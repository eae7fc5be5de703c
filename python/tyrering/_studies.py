"""Results of the design studies of issue 14: ``sweep`` and ``sensitivity``.

Both come from the JSON of the library's reports (``serde_json``, shortest round-trip
decimals: the floats are the library's bits); ``to_pandas()`` gives the table of the CLI's
``--csv`` / ``--out FILE.csv`` with its column names, in full precision.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ._results import _pandas


def _column(values: List[Any]) -> np.ndarray:
    """One column as an array: int64 when every value is a whole number, float64 (NaN for a
    missing value) when the values are numbers, else object (None for a missing value)."""
    present = [v for v in values if v is not None]
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present)
    if present and numeric:
        if len(present) == len(values) and all(isinstance(v, int) for v in present):
            return np.array(values, dtype=np.int64)
        return np.array([np.nan if v is None else float(v) for v in values], dtype=np.float64)
    return np.array(values, dtype=object)


class SweepResult:
    """A design study (``tyrering sweep``): the long form, one row per run and nominal mode,
    then one row per run and ``frf`` spec.

    Columns (:attr:`columns`, those of the CLI's CSV): ``run``, one per varied key (named as
    the key, ``tyre.inflation_pressure``), ``label``, ``family``, ``n``, ``a``,
    ``multiplicity``, ``frequency_hz``, ``damping_ratio`` (``damped``), with ``frf`` specs
    ``peak_magnitude``, ``peak_level_db``, ``db_reference``, then ``mac``, ``run_label``,
    ``status``, ``message``. ``result["tyre.inflation_pressure"]`` or ``result.frequency_hz``
    is one column as a NumPy array (rows,): int64 for whole numbers, float64 with NaN in the
    rows without a value (an FRF row's ``n``, a failed run's frequencies), object for text.

    Attributes
    ----------
    columns : list of str
        The CSV's column names, in order.
    keys : list of str
        The varied config keys.
    nominal : list of dict
        The nominal design's tracked modes (label, family, n, a, multiplicity, frequency_hz,
        damping_ratio).
    frf : list of dict
        The ``frf`` specs: ``name`` (the rows' ``label``), ``spec``, ``nominal`` peak.
    runs, failed : int
        Number of runs, and of runs with a failure (their rows say why).
    """

    def __init__(self, data: Dict[str, Any], columns: Sequence[str]):
        self._data = data
        self.columns: List[str] = list(columns)
        self.keys: List[str] = list(data["keys"])
        self.nominal: List[Dict[str, Any]] = data["nominal"]
        self.frf: List[Dict[str, Any]] = data["frf"]
        self.runs: int = data["runs"]
        self.failed: int = data["failed"]
        self.solver: Dict[str, Any] = data["solver"]
        self.wall_s: float = data["wall_s"]
        rows = data["rows"]
        self._arrays = {c: _column([r.get(c) for r in rows]) for c in self.columns}

    def __len__(self) -> int:
        return len(self._data["rows"])

    def __getitem__(self, column: str) -> np.ndarray:
        try:
            return self._arrays[column]
        except KeyError:
            raise KeyError(f"{column!r} is not a column; columns: {self.columns}") from None

    def __getattr__(self, name: str) -> np.ndarray:
        arrays = self.__dict__.get("_arrays", {})
        if name in arrays:
            return arrays[name]
        raise AttributeError(name)

    def as_dict(self) -> Dict[str, Any]:
        """The JSON object of ``--out FILE.json``."""
        return self._data

    def to_pandas(self):
        """The long form as a DataFrame with the CSV's columns (in full precision: the MAC
        is not rounded to the CSV's 4 decimals)."""
        pd = _pandas()
        return pd.DataFrame({c: self._arrays[c] for c in self.columns}, columns=self.columns)

    def __repr__(self) -> str:
        return (
            f"SweepResult({self.runs} runs of {', '.join(self.keys)}, {self.failed} failed, "
            f"{len(self.nominal)} modes, {len(self.frf)} FRF peaks, {len(self)} rows)"
        )


_SENSITIVITY_COLUMNS = [
    "mode",
    "label",
    "family",
    "n",
    "a",
    "frequency_hz",
    "parameter",
    "symbol",
    "nominal",
    "method",
    "sensitivity_frequency",
]


class SensitivityResult:
    """Normalized sensitivities (``tyrering sensitivity``): ``S = (p/f) df/dp`` of every mode
    below ``f_max`` to every parameter.

    Attributes
    ----------
    frequency : ndarray (modes, parameters) float64
        ``(p/f) df/dp``; NaN where a whole analysis lost the mode.
    damping : ndarray (modes, parameters) float64 or None
        ``(p/zeta) dzeta/dp`` (``damped=True``).
    label, family : ndarray (modes,) object
    n, a, multiplicity : ndarray (modes,) int64
    frequency_hz : ndarray (modes,) float64
    damping_ratio : ndarray (modes,) float64 or None
        The modes (rows).
    parameters, symbol, unit, method : ndarray (parameters,) object
        Config key, symbol, unit and method (``eigen`` or ``whole``) of every parameter.
    nominal, step, time_s : ndarray (parameters,) float64
        Nominal value, central-difference step and seconds of every parameter.
    timing_s : float
        Wall-clock seconds of the analysis.
    """

    def __init__(self, data: Dict[str, Any], order: Sequence[Tuple[int, int]]):
        self._data = data
        self._order = [tuple(o) for o in order]
        modes = data["modes"]
        params = data["parameters"]
        self.variant: str = data["variant"]
        self.timing_s: float = data["timing_s"]
        nan = lambda x: np.nan if x is None else x  # noqa: E731
        self.frequency = np.array(
            [[nan(x) for x in row] for row in data["frequency"]], dtype=np.float64
        ).reshape(len(modes), len(params))
        self.damping = (
            None
            if data.get("damping") is None
            else np.array(
                [[nan(x) for x in row] for row in data["damping"]], dtype=np.float64
            ).reshape(len(modes), len(params))
        )
        self.label = np.array([m["label"] for m in modes], dtype=object)
        self.family = np.array([m["family"] for m in modes], dtype=object)
        for k in ("n", "a", "multiplicity"):
            setattr(self, k, np.array([m[k] for m in modes], dtype=np.int64))
        self.frequency_hz = np.array([m["frequency_hz"] for m in modes], dtype=np.float64)
        self.damping_ratio = (
            None
            if self.damping is None
            else np.array([nan(m.get("damping_ratio")) for m in modes], dtype=np.float64)
        )
        self.parameters = np.array([p["key"] for p in params], dtype=object)
        for k in ("symbol", "unit", "method"):
            setattr(self, k, np.array([p[k] for p in params], dtype=object))
        for k in ("nominal", "step", "time_s"):
            setattr(self, k, np.array([p[k] for p in params], dtype=np.float64))

    def as_dict(self) -> Dict[str, Any]:
        """The JSON object of ``--json``."""
        return self._data

    def to_pandas(self):
        """The CLI's ``--csv`` table: one row per (mode, parameter) pair, sorted by ``|S|``
        (largest first), with its columns (``mode`` 1-based, ..., ``sensitivity_frequency``,
        with ``damped`` also ``damping_ratio``, ``sensitivity_damping``), numbers in full
        precision (the CSV rounds them for reading)."""
        pd = _pandas()
        cols: Dict[str, list] = {c: [] for c in _SENSITIVITY_COLUMNS}
        damped = self.damping is not None
        if damped:
            cols["damping_ratio"] = []
            cols["sensitivity_damping"] = []
        for i, j in self._order:
            cols["mode"].append(i + 1)
            cols["label"].append(self.label[i])
            cols["family"].append(self.family[i])
            cols["n"].append(int(self.n[i]))
            cols["a"].append(int(self.a[i]))
            cols["frequency_hz"].append(float(self.frequency_hz[i]))
            cols["parameter"].append(self.parameters[j])
            cols["symbol"].append(self.symbol[j])
            cols["nominal"].append(float(self.nominal[j]))
            cols["method"].append(self.method[j])
            cols["sensitivity_frequency"].append(float(self.frequency[i, j]))
            if damped:
                cols["damping_ratio"].append(float(self.damping_ratio[i]))
                cols["sensitivity_damping"].append(float(self.damping[i, j]))
        return pd.DataFrame(cols, columns=list(cols))

    def __repr__(self) -> str:
        return (
            f"SensitivityResult({self.variant}: {len(self.label)} modes x "
            f"{len(self.parameters)} parameters, {self.timing_s:.1f} s)"
        )
