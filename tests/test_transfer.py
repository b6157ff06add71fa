"""Transfer tables: schema, round trip and the modal stand-in's physical properties."""

from __future__ import annotations

import numpy as np
import polars as pl
import pytest

from wheelwear.transfer import SCHEMA, example_table, modal_table, transfer_array, transfer_table


def test_round_trip_and_schema():
    rng = np.random.default_rng(0)
    H = rng.normal(size=(4, 2, 2, 7)) + 1j * rng.normal(size=(4, 2, 2, 7))
    table = transfer_table(np.arange(1, 8), H)
    assert dict(table.schema) == SCHEMA
    np.testing.assert_array_equal(transfer_array(table.sample(fraction=1.0, shuffle=True, seed=1)), H)


def test_modal_table_is_a_real_field():
    """H(−n) = conj(H(n)): the response of a real system to a real excitation."""
    modes = [{"freq_hz": 100.0, "damping": 0.05, "symmetric": False, "amplitude": {"F": 1e7, "v1": 0.3}}]
    static = {"F": (1e8, 1e6)}
    n = np.linspace(0.5, 9.5, 19)
    plus = transfer_array_any(modal_table(n, 141.3, static, modes))
    minus = transfer_array_any(modal_table(-n, 141.3, static, modes))
    np.testing.assert_allclose(minus, np.conj(plus), rtol=1e-14)


def transfer_array_any(table):
    """Values of a table of any orders, shape (4, 2, 2, M), in the table's row order of n."""
    return (table["re"].to_numpy() + 1j * table["im"].to_numpy()).reshape(4, 2, 2, -1)


def test_modal_resonance_and_symmetry():
    """A lightly damped mode peaks at n = ω_r / Ω with |A| / (2ζ) above the static value; an
    antisymmetric mode enters d and t with opposite signs; v2 and phi are mirrored on wheel 2."""
    omega = 141.3
    f = 5.0 * omega / (2 * np.pi)
    modes = [{"freq_hz": f, "damping": 0.01, "symmetric": False, "amplitude": {"F": 1e7, "v2": 0.2}}]
    H = transfer_array_any(modal_table(np.array([5.0]), omega, {}, modes))[..., 0]
    assert abs(H[0, 0, 0]) == pytest.approx(1e7 / 0.02, rel=1e-12)
    assert H[0, 0, 1] == pytest.approx(-H[0, 0, 0])
    assert H[0, 1, 1] == pytest.approx(H[0, 0, 0]) and H[0, 1, 0] == pytest.approx(H[0, 0, 1])
    assert H[2, 1, 1] == pytest.approx(-H[2, 0, 0]) and H[2, 1, 0] == pytest.approx(-H[2, 0, 1])


def test_example_table_peaks_where_the_paper_says():
    """Paper §3 at 65 m/s: |d_v1| largest near n = 4, |d_F| near n = 5."""
    H = transfer_array(example_table(20))
    assert 1 + np.argmax(np.abs(H[1, 0, 0])) == 4
    assert 1 + np.argmax(np.abs(H[0, 0, 0])) == 5


@pytest.mark.parametrize(
    "mutate, field",
    [
        (lambda t: t.drop("im"), "im"),
        (lambda t: t.with_columns(pl.lit("v3").alias("quantity")), "quantity"),
        (lambda t: t.with_columns(pl.lit(3, dtype=pl.Int8).alias("contact")), "contact"),
        (lambda t: t.with_columns((pl.col("n") + 0.5).alias("n")), "transfer.n"),
        (lambda t: t.filter(~((pl.col("n") == 2) & (pl.col("quantity") == "F") & (pl.col("source") == 1) & (pl.col("contact") == 2))), "missing"),
        (lambda t: pl.concat([t, t.head(1)]), "repeated"),
        (lambda t: t.with_columns(pl.lit(float("nan")).alias("re")), "finite"),
    ],
)
def test_bad_tables_are_value_errors_naming_the_problem(mutate, field):
    table = transfer_table(np.arange(1, 4), np.ones((4, 2, 2, 3)))
    with pytest.raises(ValueError, match=field):
        transfer_array(mutate(table))
