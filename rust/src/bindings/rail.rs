//! `_core.rail_receptance`: the rail's 6×6 contact-point receptance (or slope receptance) over
//! many frequencies.

use numpy::{Complex64, PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::to_py_err;
use crate::rail::{self, Foundation, RailParameters};
use crate::Error;

/// The float stored under `key`, or a ParameterError naming the key.
fn number(py: Python<'_>, d: &Bound<'_, PyDict>, key: &str) -> PyResult<f64> {
    match d.get_item(key)? {
        Some(v) => v.extract::<f64>().map_err(|_| to_py_err(py, Error::invalid(key, v, "must be a real number"))),
        None => Err(to_py_err(py, Error::invalid(key, "missing", "is a required rail parameter"))),
    }
}

/// The Rust parameter struct from a flat dict of floats (keys = `RailParameters` field names,
/// foundations as `stiffness_<dir>`, `damping_<dir>`).
fn parameters(py: Python<'_>, d: &Bound<'_, PyDict>) -> PyResult<RailParameters> {
    let f = |dir: &str| -> PyResult<Foundation> {
        Ok(Foundation { stiffness: number(py, d, &format!("stiffness_{dir}"))?, damping: number(py, d, &format!("damping_{dir}"))? })
    };
    Ok(RailParameters {
        young_modulus: number(py, d, "young_modulus")?,
        shear_modulus: number(py, d, "shear_modulus")?,
        density: number(py, d, "density")?,
        area: number(py, d, "area")?,
        inertia_vertical: number(py, d, "inertia_vertical")?,
        inertia_lateral: number(py, d, "inertia_lateral")?,
        torsion_constant: number(py, d, "torsion_constant")?,
        shear_coefficient_vertical: number(py, d, "shear_coefficient_vertical")?,
        shear_coefficient_lateral: number(py, d, "shear_coefficient_lateral")?,
        rotary_inertia_factor: number(py, d, "rotary_inertia_factor")?,
        relaxation_time: number(py, d, "relaxation_time")?,
        head_height: number(py, d, "head_height")?,
        shear_centre_depth: number(py, d, "shear_centre_depth")?,
        vertical: f("vertical")?,
        lateral: f("lateral")?,
        longitudinal: f("longitudinal")?,
        torsional: f("torsional")?,
        speed: number(py, d, "speed")?,
    })
}

/// rail_receptance(params: dict, omega: float64[n], slope: bool = False) -> complex128[n, 6, 6]:
/// the receptance, or with `slope` the slope receptance (mean ∂_s q at the load point).
#[pyfunction]
#[pyo3(signature = (params, omega, slope = false))]
fn rail_receptance<'py>(
    py: Python<'py>,
    params: &Bound<'py, PyDict>,
    omega: PyReadonlyArray1<'py, f64>,
    slope: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = parameters(py, params)?;
    let omegas: Vec<f64> = omega.as_array().iter().copied().collect();
    let result = py.detach(|| rail::responses(&p, &omegas)).map_err(|e| to_py_err(py, e))?;
    let pick = |r: &rail::Response| if slope { r.slope } else { r.value };
    let flat: Vec<Complex64> = result.iter().flat_map(|r| pick(r).into_iter().flatten()).collect();
    let array = PyArray1::from_vec(py, flat).reshape([omegas.len(), 6, 6])?;
    Ok(array.into_any())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(rail_receptance, m)?)
}
