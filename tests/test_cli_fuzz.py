"""``--config`` fuzzed: any TOML file is either a valid run or one named error (exit 2), never a traceback.

Hypothesis writes random TOML (with tomli_w): real and made-up groups and keys, values of every TOML type (numbers
near, far from and outside the valid ranges, NaN and infinities, strings, booleans, arrays, nested tables, dates),
and ``nsamt-mj config dump --config FILE`` runs in-process on it. Deterministic (derandomized) and bounded.
"""

from __future__ import annotations

import datetime
import math
import tomllib

import tomli_w
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nsamt_mj import params as params_mod
from nsamt_mj.cli import main
from nsamt_mj.params import Params

DEFAULTS = params_mod.to_dict(Params())
GROUPS = sorted(DEFAULTS)
KEYS = sorted({k for group in DEFAULTS.values() for k in group})

names = st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12)
numbers = st.one_of(
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, 1, -1, 2, 1e-12, 1e-7, 1e-3, 0.5, 1e6, 1e300, -0.0]),
)
scalars = st.one_of(numbers, st.booleans(), st.text(max_size=8),
                    st.datetimes(min_value=datetime.datetime(1900, 1, 1), max_value=datetime.datetime(2100, 1, 1)),
                    st.dates())
values = st.recursive(scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                       st.dictionaries(names, inner, max_size=3)), max_leaves=6)


def _mostly(draw, real: list[str]) -> str:
    """A real name nine times in ten, else a made-up one."""
    # Hypothesis favours small draws (0 most of all), so 0 is the common case here.
    return draw(names) if draw(st.integers(0, 9)) == 9 or not real else draw(st.sampled_from(real))


@st.composite
def perturbed(draw, group: str, key: str):
    """A value for a real key: mostly its default scaled (in, at and outside its range), sometimes anything."""
    default = DEFAULTS[group][key]
    if draw(st.integers(0, 4)) == 4:
        return draw(values)
    if isinstance(default, bool) or isinstance(default, str):
        return draw(st.booleans() if isinstance(default, bool) else st.sampled_from(["", default, "RK4", "x"]))
    if isinstance(default, list):
        return [draw(perturbed_number(x)) for x in default] if draw(st.booleans()) else draw(st.lists(numbers))
    return draw(perturbed_number(default))


@st.composite
def perturbed_number(draw, default: float | int):
    scale = draw(st.sampled_from([0.0, 1e-9, 0.01, 0.5, 0.9, 1.0, 1.1, 2.0, 100.0, 1e9, -1.0]))
    value = default * scale
    if isinstance(default, int):
        return int(value) if abs(value) < 2**63 else default
    return value if math.isfinite(value) else draw(numbers)


@st.composite
def configs(draw) -> dict:
    out: dict = {}
    for _ in range(draw(st.integers(0, 4))):
        group = _mostly(draw, GROUPS)
        if draw(st.integers(0, 19)) == 19:
            out[group] = draw(scalars)  # a group that is not a table
            continue
        table = out.setdefault(group, {}) if isinstance(out.get(group, {}), dict) else {}
        for _ in range(draw(st.integers(0, 4))):
            key = _mostly(draw, sorted(DEFAULTS.get(group, {})) or KEYS)
            real = group in DEFAULTS and key in DEFAULTS[group]
            table[key] = draw(perturbed(group, key) if real else values)
        out[group] = table
    return out


@settings(max_examples=150, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(config=configs())
def test_any_toml_config_is_a_run_or_a_named_error(config, tmp_path, capsys):
    path = tmp_path / "fuzz.toml"
    path.write_text(tomli_w.dumps(config))
    code = main(["config", "dump", "--config", str(path)])
    out, err = capsys.readouterr()
    assert code in (0, 2), err
    assert "Traceback" not in err
    if code == 2:
        assert err.startswith("nsamt-mj: error: ") and err.count("\n") == 1, err
        assert out == ""
    else:
        assert err == ""
        dumped = params_mod.from_dict(tomllib.loads(out))  # a valid run: the dump is a complete, valid set
        assert dumped == params_mod.load(path)
