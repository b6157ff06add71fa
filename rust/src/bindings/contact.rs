//! Python bindings of the contact mechanics: Hertz ([`crate::hertz`]) and Kalker
//! ([`crate::kalker`]). SI units throughout.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::bindings::{float_entry, real_value, to_py_err};
use crate::hertz::{ellipe, ellipk, WheelRailGeometry};
use crate::kalker::kalker_coefficients as kalker_table;

/// Hertz contact of the wheel on the rail head. `params` holds floats (SI): static_load (N),
/// wheel_radius, wheel_transverse_radius, rail_transverse_radius (m; inf = straight),
/// youngs_modulus (Pa), poisson_ratio. Returns (a_c, b_c, delta, p0, k_H, C_H) in
/// (m, m, m, Pa, N/m, N/m^1.5); a_c along the rolling direction.
#[pyfunction]
fn hertz_contact(py: Python<'_>, params: &Bound<'_, PyDict>) -> PyResult<(f64, f64, f64, f64, f64, f64)> {
    let geometry = WheelRailGeometry {
        load: float_entry(params, "static_load")?,
        wheel_radius: float_entry(params, "wheel_radius")?,
        wheel_transverse_radius: float_entry(params, "wheel_transverse_radius")?,
        rail_transverse_radius: float_entry(params, "rail_transverse_radius")?,
        youngs_modulus: float_entry(params, "youngs_modulus")?,
        poisson_ratio: float_entry(params, "poisson_ratio")?,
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
    let (aob, nu) = (real_value("axis_ratio", axis_ratio)?, real_value("poisson_ratio", poisson_ratio)?);
    let c = kalker_table(aob, nu).map_err(|e| to_py_err(py, e))?;
    Ok((c.c11, c.c22, c.c23, c.c33))
}

/// The complete elliptic integrals (K(m), E(m)) for the parameter m ∈ [0, 1).
#[pyfunction]
fn elliptic_integrals(py: Python<'_>, m: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
    let m = real_value("m", m)?;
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
