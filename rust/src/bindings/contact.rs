//! Python bindings of the contact mechanics: Hertz ([`crate::hertz`]) and Kalker
//! ([`crate::kalker`]). SI units throughout.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::bindings::to_py_err;
use crate::hertz::{ellipe, ellipk, WheelRailGeometry};
use crate::kalker::kalker_coefficients as kalker_table;
use crate::Error;

/// The float stored under `key` in `params`; a missing or non-real entry is a ParameterError
/// naming the key.
fn float_entry(py: Python<'_>, params: &Bound<'_, PyDict>, key: &str) -> PyResult<f64> {
    match params.get_item(key)? {
        None => Err(to_py_err(py, Error::invalid(key, "missing", "is a required parameter"))),
        Some(value) => value.extract::<f64>().map_err(|_| {
            let shown = value.repr().map(|r| r.to_string()).unwrap_or_else(|_| "?".into());
            to_py_err(py, Error::invalid(key, shown, "must be a real number"))
        }),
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
fn kalker_coefficients(py: Python<'_>, axis_ratio: f64, poisson_ratio: f64) -> PyResult<(f64, f64, f64, f64)> {
    let c = kalker_table(axis_ratio, poisson_ratio).map_err(|e| to_py_err(py, e))?;
    Ok((c.c11, c.c22, c.c23, c.c33))
}

/// The complete elliptic integrals (K(m), E(m)) for the parameter m ∈ [0, 1).
#[pyfunction]
fn elliptic_integrals(py: Python<'_>, m: f64) -> PyResult<(f64, f64)> {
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
