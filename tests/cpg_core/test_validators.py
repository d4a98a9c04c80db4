"""The one number check (cpg_core.errors.finite / integer / finite_range): what it accepts, and a message that
names the parameter, the value and what is allowed."""
import math

import numpy as np
import pytest

from cpg_core.errors import CpgConfigError, finite, finite_range, integer, is_finite_real


@pytest.mark.parametrize("value", [0, -3, 2.5, np.float64(1.5), np.int32(7), np.float32(0.25)])
def test_finite_reals_are_accepted_as_floats(value):
    assert is_finite_real(value)
    out = finite("x", value)
    assert isinstance(out, float) and out == float(value)


@pytest.mark.parametrize("value", [True, False, np.bool_(True), "1.0", None, [1.0], math.nan, math.inf, -math.inf,
                                   10 ** 400, complex(1, 0)])
def test_anything_else_is_rejected_naming_the_value(value):
    assert not is_finite_real(value)
    with pytest.raises(CpgConfigError) as exc:
        finite("gain", value)
    assert exc.value.parameter == "gain" and str(exc.value).startswith("gain = ")
    assert "expected a finite number" in str(exc.value)


def test_bounds_and_their_text():
    assert finite("a", 0.0, 0.0, 1.0) == 0.0 and finite("a", 1.0, 0.0, 1.0) == 1.0   # inclusive by default
    with pytest.raises(CpgConfigError, match=r"a = 1.5 is not allowed: expected a finite number in \[0, 1\] Hz$"):
        finite("a", 1.5, 0.0, 1.0, unit="Hz")
    with pytest.raises(CpgConfigError, match=r"expected a finite number > 0$"):
        finite("dt", 0.0, 0.0, lo_open=True)
    with pytest.raises(CpgConfigError, match=r"in \[0, 1\)$"):
        finite("lag", 1.0, 0.0, 1.0, hi_open=True)
    with pytest.raises(CpgConfigError, match="a cycle fraction"):
        finite("lag", -0.1, 0.0, 1.0, "a cycle fraction in [0, 1)")


def test_integer_and_range():
    assert integer("n", np.int64(3), 1) == 3
    for bad in (True, 2.0, "3", 0):
        with pytest.raises(CpgConfigError, match=r"expected an integer >= 1"):
            integer("n", bad, 1)
    assert finite_range("r", (0, 5)) == (0.0, 5.0)
    assert finite_range("r", np.array([0.1, 0.2])) == (0.1, 0.2)
    for bad in ([1.0], [2.0, 1.0], [0.0, math.inf], "ab", 3, {"a": 1, "b": 2}, [True, 2.0]):
        with pytest.raises(CpgConfigError, match=r"r = .* expected \[min, max\], two finite numbers with min < max"):
            finite_range("r", bad)
    with pytest.raises(CpgConfigError, match=r"and min > 0$"):
        finite_range("f", [0.0, 5.0], 0.0, strict=True)


def test_quote_keeps_a_value_at_the_limit_and_cuts_one_longer():
    from cpg_core.errors import QUOTE_MAX_CHARS, quote   # the mutation run found these limits unpinned
    n = QUOTE_MAX_CHARS
    at_limit = "x" * n                                         # not cut as a string: its repr (n + 2) is
    assert quote(at_limit) == f"{repr(at_limit)[:n]}… ({n + 2} characters of repr)"
    assert quote("x" * (n - 2)) == repr("x" * (n - 2))          # a repr of exactly n characters is kept whole
    longer = "y" * (n + 1)
    assert quote(longer) == f"{repr('y' * n)[:n]}… ({n + 1} characters)"
    assert quote(b"z" * (n + 1)).endswith(f"… ({n + 1} bytes)")
    assert quote(list(range(n + 1))).endswith(f"… ({n + 1} items)")
    assert quote([0] * 3) == "[0, 0, 0]"                       # short: the whole repr
    big = 10 ** 80                                             # not sized: cut after repr
    assert quote(big) == f"{repr(big)[:n]}… ({len(repr(big))} characters of repr)"


def test_bounds_text_for_open_and_infinite_ends():
    from cpg_core.errors import finite
    cases = [((0.0, math.inf, False, False), "a finite number >= 0"),
             ((0.0, math.inf, True, False), "a finite number > 0"),
             ((-math.inf, 5.0, False, False), "a finite number <= 5"),
             ((-math.inf, 5.0, False, True), "a finite number < 5"),
             ((-1.0, 2.0, True, True), "a finite number in (-1, 2)"),
             ((-1.0, 2.0, False, False), "a finite number in [-1, 2]"),
             ((-math.inf, math.inf, False, False), "a finite number")]
    for (lo, hi, lo_open, hi_open), text in cases:
        with pytest.raises(ValueError) as err:
            finite("x", "bad", lo, hi, lo_open=lo_open, hi_open=hi_open)
        assert str(err.value).endswith(f"expected {text}"), (str(err.value), text)


def test_integer_bounds_are_inclusive_and_named():
    assert integer("n", 1, 1, 3) == 1 and integer("n", 3, 1, 3) == 3 and integer("n", -2) == -2
    assert type(integer("n", np.int32(2), 1, 3)) is int
    for bad in (0, 4):
        with pytest.raises(CpgConfigError, match=rf"^n = {bad} is not allowed: expected an integer in \[1, 3\]$"):
            integer("n", bad, 1, 3)
    with pytest.raises(CpgConfigError, match=r"expected an integer <= 3$"):
        integer("n", 4, hi=3)
    with pytest.raises(CpgConfigError, match=r"expected 0 \(off\) or 1\.\.99$"):
        integer("p", 100, 0, 99, "0 (off) or 1..99")
    with pytest.raises(CpgConfigError, match=r"expected an integer$"):
        integer("n", 1.5)


def test_finite_range_edges():
    assert finite_range("r", [0.0, 5.0], 0.0) == (0.0, 5.0)                   # min itself allowed unless strict
    assert finite_range("r", [-3, -1]) == (-3.0, -1.0)                        # no floor: negative is fine
    assert finite_range("r", [0.5, 5.0], 0.0, strict=True) == (0.5, 5.0)
    with pytest.raises(CpgConfigError, match=r"^r = \[-1\.0, 5\.0\] is not allowed: .* and min >= 0$"):
        finite_range("r", [-1.0, 5.0], 0.0)
    with pytest.raises(CpgConfigError, match=r"^r = \[2\.0, 2\.0\] is not allowed"):     # min < max, not <=
        finite_range("r", [2.0, 2.0])
    with pytest.raises(CpgConfigError, match=r"^r = \[1\.0, 2\.0, 3\.0\] is not allowed"):  # three: refused whole
        finite_range("r", [1.0, 2.0, 3.0])
    with pytest.raises(CpgConfigError, match=r"^r = \[1\.0, 'x'\] is not allowed: expected \[min, max\]"):
        finite_range("r", [1.0, "x"])                                      # the pair is named, not the item


def test_is_finite_real_on_huge_ints_and_numpy():
    assert is_finite_real(10 ** 300) and not is_finite_real(10 ** 400)    # beyond float range: not finite
    assert is_finite_real(np.float32(1.5)) and not is_finite_real(np.float64("nan"))
    assert not is_finite_real(np.bool_(True)) and not is_finite_real(None)


def test_undeclared_parameter_reason_names_the_first_unknown_and_the_settable_ones():
    from types import SimpleNamespace
    from cpg_core.errors import undeclared_parameter_reason
    ps = [SimpleNamespace(name="gait"), SimpleNamespace(name="nosuch"), SimpleNamespace(name="other")]
    assert undeclared_parameter_reason(ps, ["gait", "rate_hz"]) == \
        "parameter 'nosuch' is not declared by this node: expected one of ['gait', 'rate_hz']"
    assert undeclared_parameter_reason(ps, ["gait", "rate_hz", "profile"], ["rate_hz", "gait"]).endswith(
        "expected one of ['gait', 'rate_hz']")
    assert undeclared_parameter_reason([SimpleNamespace(name="gait")], ["gait"]).startswith("parameter '?'")


def test_open_ends_compare_values_not_objects():
    zero = float("0")                                  # equal to the bound, another object
    with pytest.raises(CpgConfigError, match=r"> 0$"):
        finite("dt", zero, 0.0, lo_open=True)
    with pytest.raises(CpgConfigError, match=r"and min > 0$"):
        finite_range("f", [float("0"), 5.0], 0.0, strict=True)
    with pytest.raises(CpgConfigError, match=r"expected \[min, max\], two finite numbers with min < max$"):
        finite_range("r", [3.0, 1.0])                  # no floor given: none in the text
