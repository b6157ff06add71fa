//! `_core.transfer_array`: a transfer table's columns, read through the Arrow PyCapsule interface
//! ([`super::arrow`]), checked and packed by [`crate::transfer`].

use numpy::ndarray::Array4;
use numpy::{Complex64, PyArray4};
use pyo3::prelude::*;

use super::arrow::{for_each_text, numbers};
use super::to_py_err;
use crate::transfer::{self, Columns};

/// The index in [`transfer::QUANTITIES`] of every entry of the text column `names`; any other
/// entry (or a null) is a ParameterError showing it.
fn quantity_codes(names: &Bound<'_, PyAny>) -> PyResult<Vec<u8>> {
    let mut codes = Vec::new();
    for_each_text("transfer.quantity", names, |name| {
        match name.and_then(|bytes| std::str::from_utf8(bytes).ok()).and_then(transfer::quantity_index) {
            Some(code) => Ok(codes.push(code)),
            None => Err(transfer::unknown_quantity(name.map_or("None".into(), |b| format!("'{}'", String::from_utf8_lossy(b))))),
        }
    })?;
    Ok(codes)
}

/// transfer_array(n, quantity, contact, source, re, im) -> complex128[4, 2, 2, N]: the columns
/// (polars Series or any object with `__arrow_c_stream__`; `quantity` text, the others numbers)
/// of a transfer table checked and packed as [q][contact − 1][source − 1][n − 1]. A
/// ParameterError names the first bad column or entry.
#[pyfunction]
fn transfer_array<'py>(
    py: Python<'py>,
    n: &Bound<'py, PyAny>,
    quantity: &Bound<'py, PyAny>,
    contact: &Bound<'py, PyAny>,
    source: &Bound<'py, PyAny>,
    re: &Bound<'py, PyAny>,
    im: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray4<Complex64>>> {
    let codes = quantity_codes(quantity)?;
    let (contact, source) = (numbers("transfer.contact", contact)?, numbers("transfer.source", source)?);
    let (n, re, im) = (numbers("transfer.n", n)?, numbers("transfer.re", re)?, numbers("transfer.im", im)?);
    let columns = Columns { n: &n, quantity: &codes, contact: &contact, source: &source, re: &re, im: &im };
    let packed = transfer::pack(&columns).map_err(|e| to_py_err(py, e))?;
    let array = Array4::from_shape_vec((4, 2, 2, packed.n_max), packed.values).expect("16 N values");
    Ok(PyArray4::from_owned_array(py, array))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("TRANSFER_QUANTITIES", transfer::QUANTITIES.to_vec())?;
    m.add_function(wrap_pyfunction!(transfer_array, m)?)
}
