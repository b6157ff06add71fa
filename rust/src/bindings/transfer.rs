//! `_core.transfer_array`: a transfer table's columns checked and packed by [`crate::transfer`].

use std::borrow::Cow;

use numpy::ndarray::Array4;
use numpy::{Complex64, PyArray4, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyString};

use super::to_py_err;
use crate::transfer::{self, Columns};

/// The values of a float64 column, borrowed when contiguous.
fn column<'a>(a: &'a PyReadonlyArray1<'_, f64>) -> Cow<'a, [f64]> {
    a.as_slice().map(Cow::Borrowed).unwrap_or_else(|_| Cow::Owned(a.as_array().to_vec()))
}

/// The index in [`transfer::QUANTITIES`] of every entry of `names` (a list of str); any other
/// entry (a different string, None, ...) is a ParameterError showing its repr.
fn quantity_codes(names: &Bound<'_, PyList>) -> PyResult<Vec<u8>> {
    names
        .iter()
        .map(|item| {
            let known = item.cast::<PyString>().ok().and_then(|s| s.to_str().ok()).and_then(transfer::quantity_index);
            match known {
                Some(code) => Ok(code),
                None => Err(to_py_err(item.py(), transfer::unknown_quantity(item.repr()?))),
            }
        })
        .collect()
}

/// transfer_array(n, quantity, contact, source, re, im) -> complex128[4, 2, 2, N]: the rows of a
/// transfer table (float64 columns except `quantity`, a list of names) checked and packed as
/// [q][contact − 1][source − 1][n − 1]; a ParameterError names the first bad column or entry.
#[pyfunction]
fn transfer_array<'py>(
    py: Python<'py>,
    n: PyReadonlyArray1<'py, f64>,
    quantity: &Bound<'py, PyList>,
    contact: PyReadonlyArray1<'py, f64>,
    source: PyReadonlyArray1<'py, f64>,
    re: PyReadonlyArray1<'py, f64>,
    im: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray4<Complex64>>> {
    let codes = quantity_codes(quantity)?;
    let (n, contact, source, re, im) = (column(&n), column(&contact), column(&source), column(&re), column(&im));
    let columns = Columns { n: &n, quantity: &codes, contact: &contact, source: &source, re: &re, im: &im };
    let packed = transfer::pack(&columns).map_err(|e| to_py_err(py, e))?;
    let array = Array4::from_shape_vec((4, 2, 2, packed.n_max), packed.values).expect("16 N values");
    Ok(PyArray4::from_owned_array(py, array))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("TRANSFER_QUANTITIES", transfer::QUANTITIES.to_vec())?;
    m.add_function(wrap_pyfunction!(transfer_array, m)?)
}
