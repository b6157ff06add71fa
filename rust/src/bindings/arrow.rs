//! Reading a column (e.g. a polars Series) through the Arrow PyCapsule interface: the object's
//! `__arrow_c_stream__()` hands over an Arrow C stream (Arrow C data interface), whose chunks are
//! read here in place, without a Python object per entry.
//!
//! Numbers of any fixed-width integer or float type are read as f64 and strings (utf8, large utf8
//! and utf8 view layouts) as byte slices; a null entry becomes NaN or `None`.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr;

use pyo3::prelude::*;
use pyo3::types::PyCapsule;

use super::to_py_err;
use crate::Error;

#[repr(C)]
struct ArrowSchema {
    format: *const c_char,
    name: *const c_char,
    metadata: *const c_char,
    flags: i64,
    n_children: i64,
    children: *mut *mut ArrowSchema,
    dictionary: *mut ArrowSchema,
    release: Option<unsafe extern "C" fn(*mut ArrowSchema)>,
    private_data: *mut c_void,
}

#[repr(C)]
struct ArrowArray {
    length: i64,
    null_count: i64,
    offset: i64,
    n_buffers: i64,
    n_children: i64,
    buffers: *mut *const c_void,
    children: *mut *mut ArrowArray,
    dictionary: *mut ArrowArray,
    release: Option<unsafe extern "C" fn(*mut ArrowArray)>,
    private_data: *mut c_void,
}

#[repr(C)]
struct ArrowArrayStream {
    get_schema: Option<unsafe extern "C" fn(*mut ArrowArrayStream, *mut ArrowSchema) -> c_int>,
    get_next: Option<unsafe extern "C" fn(*mut ArrowArrayStream, *mut ArrowArray) -> c_int>,
    get_last_error: Option<unsafe extern "C" fn(*mut ArrowArrayStream) -> *const c_char>,
    release: Option<unsafe extern "C" fn(*mut ArrowArrayStream)>,
    private_data: *mut c_void,
}

impl ArrowSchema {
    const EMPTY: ArrowSchema = ArrowSchema {
        format: ptr::null(),
        name: ptr::null(),
        metadata: ptr::null(),
        flags: 0,
        n_children: 0,
        children: ptr::null_mut(),
        dictionary: ptr::null_mut(),
        release: None,
        private_data: ptr::null_mut(),
    };
}

impl Drop for ArrowSchema {
    fn drop(&mut self) {
        if let Some(release) = self.release {
            // SAFETY: a schema with a release callback was filled in by the producer, which
            // expects exactly one call of it.
            unsafe { release(self) }
        }
    }
}

impl ArrowArray {
    const EMPTY: ArrowArray = ArrowArray {
        length: 0,
        null_count: 0,
        offset: 0,
        n_buffers: 0,
        n_children: 0,
        buffers: ptr::null_mut(),
        children: ptr::null_mut(),
        dictionary: ptr::null_mut(),
        release: None,
        private_data: ptr::null_mut(),
    };

    /// Buffer `i` (null if absent), or an error if the layout has fewer buffers.
    fn buffer(&self, i: usize) -> Result<*const u8, String> {
        if i < self.n_buffers as usize {
            // SAFETY: `buffers` holds `n_buffers` pointers (Arrow C data interface).
            Ok(unsafe { *self.buffers.add(i) } as *const u8)
        } else {
            Err(format!("array with {} buffers where buffer {i} was expected", self.n_buffers))
        }
    }

    /// Whether entry `i` (0-based, before the array's offset) is not null.
    ///
    /// # Safety
    /// `i < self.length` and the array is valid.
    unsafe fn is_valid(&self, i: usize) -> bool {
        let bits = *self.buffers;
        let at = self.offset as usize + i;
        bits.is_null() || (*(bits as *const u8).add(at / 8) >> (at % 8)) & 1 == 1
    }
}

impl Drop for ArrowArray {
    fn drop(&mut self) {
        if let Some(release) = self.release {
            // SAFETY: as for the schema.
            unsafe { release(self) }
        }
    }
}

/// The Arrow C stream of `column` (its `__arrow_c_stream__()`), kept alive by the capsule.
struct Stream<'py> {
    capsule: Bound<'py, PyCapsule>,
}

impl<'py> Stream<'py> {
    fn of(column: &Bound<'py, PyAny>) -> PyResult<Self> {
        let capsule = column.call_method0("__arrow_c_stream__")?.cast_into::<PyCapsule>()?;
        capsule.pointer_checked(Some(c"arrow_array_stream"))?;
        Ok(Stream { capsule })
    }

    fn raw(&self) -> PyResult<*mut ArrowArrayStream> {
        Ok(self.capsule.pointer_checked(Some(c"arrow_array_stream"))?.as_ptr() as *mut ArrowArrayStream)
    }

    /// The message of a failed stream call.
    fn failure(&self, raw: *mut ArrowArrayStream, what: &str, code: c_int) -> String {
        // SAFETY: `raw` is the live stream; its error string is valid until the next call.
        let detail = unsafe { (*raw).get_last_error.map(|f| f(raw)) }
            .filter(|p| !p.is_null())
            .map(|p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
            .unwrap_or_default();
        format!("Arrow stream {what} failed (code {code}) {detail}")
    }

    /// The stream's format string (e.g. "g" for float64, "vu" for utf8 view).
    fn format(&self) -> PyResult<String> {
        let raw = self.raw()?;
        let mut schema = ArrowSchema::EMPTY;
        // SAFETY: `raw` points to a live stream owned by the capsule.
        let code = unsafe { (*raw).get_schema.map_or(-1, |f| f(raw, &mut schema)) };
        if code != 0 || schema.format.is_null() {
            return Err(pyo3::exceptions::PyRuntimeError::new_err(self.failure(raw, "get_schema", code)));
        }
        // SAFETY: the producer filled in a NUL-terminated format.
        Ok(unsafe { CStr::from_ptr(schema.format) }.to_string_lossy().into_owned())
    }

    /// Calls `read` on every chunk of the stream, in order.
    fn for_each_chunk(&self, mut read: impl FnMut(&ArrowArray) -> Result<(), String>) -> PyResult<()> {
        let raw = self.raw()?;
        loop {
            let mut array = ArrowArray::EMPTY;
            // SAFETY: as in `format`; a released (`release == None`) array marks the end.
            let code = unsafe { (*raw).get_next.map_or(-1, |f| f(raw, &mut array)) };
            if code != 0 {
                return Err(pyo3::exceptions::PyRuntimeError::new_err(self.failure(raw, "get_next", code)));
            }
            if array.release.is_none() {
                return Ok(());
            }
            read(&array).map_err(pyo3::exceptions::PyRuntimeError::new_err)?;
        }
    }
}

/// The entries of a numeric `column` as f64 (nulls as NaN). A column of any other type is a
/// ParameterError for `field` showing the column's dtype.
pub(crate) fn numbers(field: &str, column: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let stream = Stream::of(column)?;
    let format = stream.format()?;
    let convert: fn(*const u8, usize) -> f64 = match format.as_str() {
        // SAFETY (each): the value buffer of a fixed-width array holds offset + length values.
        "c" => |p, i| unsafe { *(p as *const i8).add(i) as f64 },
        "C" => |p, i| unsafe { *p.add(i) as f64 },
        "s" => |p, i| unsafe { *(p as *const i16).add(i) as f64 },
        "S" => |p, i| unsafe { *(p as *const u16).add(i) as f64 },
        "i" => |p, i| unsafe { *(p as *const i32).add(i) as f64 },
        "I" => |p, i| unsafe { *(p as *const u32).add(i) as f64 },
        "l" => |p, i| unsafe { *(p as *const i64).add(i) as f64 },
        "L" => |p, i| unsafe { *(p as *const u64).add(i) as f64 },
        "f" => |p, i| unsafe { *(p as *const f32).add(i) as f64 },
        "g" => |p, i| unsafe { *(p as *const f64).add(i) },
        _ => return Err(to_py_err(column.py(), Error::invalid(field, format!("'{} column'", dtype(column)), "must hold numbers"))),
    };
    let mut out = Vec::new();
    stream.for_each_chunk(|array| {
        let values = array.buffer(1)?;
        let (offset, length) = (array.offset as usize, array.length as usize);
        // SAFETY: i < length, and the buffers match the format read above.
        out.extend((0..length).map(|i| unsafe { if array.is_valid(i) { convert(values, offset + i) } else { f64::NAN } }));
        Ok(())
    })?;
    Ok(out)
}

/// The dtype of `column` as Python shows it, for error messages.
fn dtype(column: &Bound<'_, PyAny>) -> String {
    column.getattr("dtype").and_then(|d| d.str()).map(|s| s.to_string()).unwrap_or_else(|_| "unknown".into())
}

/// The layouts of Arrow string arrays.
#[derive(Clone, Copy)]
enum TextLayout {
    /// "u": i32 offsets into one data buffer.
    Offsets32,
    /// "U": i64 offsets.
    Offsets64,
    /// "vu": 16-byte views (see [`text_at`]).
    Views,
}

/// Calls `visit` with every entry of a string `column` (its UTF-8 bytes; `None` for a null). A
/// column of any other type is a ParameterError for `field` showing the column's dtype.
pub(crate) fn for_each_text(
    field: &str,
    column: &Bound<'_, PyAny>,
    mut visit: impl FnMut(Option<&[u8]>) -> crate::Result<()>,
) -> PyResult<()> {
    let py = column.py();
    let stream = Stream::of(column)?;
    let layout = match stream.format()?.as_str() {
        "u" => TextLayout::Offsets32,
        "U" => TextLayout::Offsets64,
        "vu" => TextLayout::Views,
        _ => return Err(to_py_err(py, Error::invalid(field, format!("'{} column'", dtype(column)), "must hold text"))),
    };
    let mut failure = None;
    stream.for_each_chunk(|array| {
        let (offset, length) = (array.offset as usize, array.length as usize);
        for i in 0..length {
            // SAFETY: i < length; the buffers are those of `layout`.
            let text = unsafe { if array.is_valid(i) { Some(text_at(array, layout, offset + i)?) } else { None } };
            if let Err(e) = visit(text) {
                failure = Some(e);
                return Ok(());
            }
        }
        Ok(())
    })?;
    failure.map_or(Ok(()), |e| Err(to_py_err(py, e)))
}

/// The bytes of entry `at` (offset included) of a string array of `layout`.
///
/// # Safety
/// `at` is within the array and the array has `layout`.
unsafe fn text_at(array: &ArrowArray, layout: TextLayout, at: usize) -> Result<&[u8], String> {
    let (start, end, data) = match layout {
        TextLayout::Offsets32 => {
            let offsets = array.buffer(1)? as *const i32;
            (*offsets.add(at) as usize, *offsets.add(at + 1) as usize, array.buffer(2)?)
        }
        TextLayout::Offsets64 => {
            let offsets = array.buffer(1)? as *const i64;
            (*offsets.add(at) as usize, *offsets.add(at + 1) as usize, array.buffer(2)?)
        }
        TextLayout::Views => {
            // A 16-byte view: length (i32), then the bytes inline if at most 12, else a 4-byte
            // prefix, the index of the data buffer (after validity and views) and the offset.
            let view = array.buffer(1)?.add(16 * at);
            let length = (view as *const i32).read_unaligned() as usize;
            if length <= 12 {
                return Ok(std::slice::from_raw_parts(view.add(4), length));
            }
            let index = (view.add(8) as *const i32).read_unaligned() as usize;
            let start = (view.add(12) as *const i32).read_unaligned() as usize;
            // The last buffer holds the data buffers' sizes, so index + 2 must stay below it.
            if index + 3 > array.n_buffers as usize {
                return Err(format!("utf8 view refers to data buffer {index} of {}", array.n_buffers - 3));
            }
            (start, start + length, array.buffer(index + 2)?)
        }
    };
    Ok(std::slice::from_raw_parts(data.add(start), end - start))
}
