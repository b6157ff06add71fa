//! Python bindings of the contact mechanics: Hertz ([`crate::hertz`]) and Kalker
//! ([`crate::kalker`]). SI units throughout.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

use crate::bindings::to_py_err;
use crate::hertz::{ellipe, ellipk, WheelRailGeometry};
use crate::kalker::kalker_coefficients as kalker_table;
use crate::Error;

/// `value` as a real number for the parameter `field`: a bool or a non-number is a
/// ParameterError (ValueError) naming the field, not a TypeError.
fn real_value(py: Python<'_>, field: &str, value: &Bound<'_, PyAny>) -> PyResult<f64> {
    let shown = || value.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
    if value.is_instance_of::<PyBool>() {
        return Err(to_py_err(py, Error::invalid(field, shown(), "must be a real number, not a bool")));
    }
    value
        .extract::<f64>()
        .map_err(|_| to_py_err(py, Error::invalid(field, shown(), "must be a real number")))
}

/// The float stored under `key` in `params`; a missing or non-real entry is a ParameterError
/// naming the key.
fn float_entry(py: Python<'_>, params: &Bound<'_, PyDict>, key: &str) -> PyResult<f64> {
    match params.get_item(key)? {
        None => Err(to_py_err(py, Error::invalid(key, "missing", "is a required parameter"))),
        Some(value) => real_value(py, key, &value),
    }
}

/// Hertz contact of the wheel on the rail head. `params` holds floats (SI): static_load (N),
/// wheel_radius, wheel_transverse_radius, rail_transverse_radius (m; inf = straight),
/// youngs_modulus (Pa), poisson_ratio. Returns (a_c, b_c, delta, p0, k_H, C_H) in
/// (m, m, m, Pa, N/m, N/m^1.5); a_c along the rolling direction.
#[pyfunction]
fn hertz_contact(py: Python<'_>, params: &Bound<'_, PyDict>) -> PyResult<(f64, f64, f64, f64, f64, f64)> {
    let geometry = WheelRailGeometry {
        load: float_entry(py, params, "static_load")?,
        wheel_radius: float_entry(py, params, "wheel_radius")?,
        wheel_transverse_radius: float_entry(py, params, "wheel_transverse_radius")?,
        rail_transverse_radius: float_entry(py, params, "rail_transverse_radius")?,
        youngs_modulus: float_entry(py, params, "youngs_modulus")?,
        poisson_ratio: float_entry(py, params, "poisson_ratio")?,
    };
    let h = geometry.solve().map_err(|e| to_py_err(py, e))?;
    Ok((h.a, h.b, h.delta, h.p0, h.k_h, h.c_h))
}

/// Kalker's (C11, C22, C23, C33) for the semi-axis ratio a/b (a along the rolling direction) and
/// Poisson's ratio.
#[pyfunction]
fn kalker_coefficients(
    py: Python<'_>,
    axis_ratio: &Bound<'_, PyAny>,
    poisson_ratio: &Bound<'_, PyAny>,
) -> PyResult<(f64, f64, f64, f64)> {
    let (aob, nu) = (real_value(py, "axis_ratio", axis_ratio)?, real_value(py, "poisson_ratio", poisson_ratio)?);
    let c = kalker_table(aob, nu).map_err(|e| to_py_err(py, e))?;
    Ok((c.c11, c.c22, c.c23, c.c33))
}

/// The complete elliptic integrals (K(m), E(m)) for the parameter m ∈ [0, 1).
#[pyfunction]
fn elliptic_integrals(py: Python<'_>, m: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
    let m = real_value(py, "m", m)?;
    let k = ellipk(m).map_err(|e| to_py_err(py, e))?;
    let e = ellipe(m).map_err(|e| to_py_err(py, e))?;
    Ok((k, e))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(hertz_contact, m)?)?;
    m.add_function(wrap_pyfunction!(kalker_coefficients, m)?)?;
    m.add_function(wrap_pyfunction!(elliptic_integrals, m)?)?;
    Ok(())
}
