//! Buffers aligned to a 64-byte cache line, so that no 512-bit vector access to them at a
//! multiple of its width spans two lines (a split access costs about two). Vectors from the
//! allocator are only 16-byte aligned, and most 512-bit loads from them split.

use std::ops::{Deref, DerefMut};

use num_complex::Complex64;

/// One cache line of four complex numbers.
#[derive(Debug, Clone, Copy)]
#[repr(C, align(64))]
struct Line([Complex64; 4]);

const LINE: usize = 4;

/// A fixed-length slice of complex numbers starting on a cache line.
#[derive(Debug, Clone)]
pub struct AlignedComplex {
    lines: Vec<Line>,
    len: usize,
}

impl AlignedComplex {
    /// `len` zeros.
    pub fn zeros(len: usize) -> Self {
        AlignedComplex { lines: vec![Line([Complex64::new(0.0, 0.0); LINE]); len.div_ceil(LINE)], len }
    }

    /// A copy of `values`.
    pub fn from_slice(values: &[Complex64]) -> Self {
        let mut buffer = Self::zeros(values.len());
        buffer.copy_from_slice(values);
        buffer
    }
}

impl Deref for AlignedComplex {
    type Target = [Complex64];
    fn deref(&self) -> &[Complex64] {
        // SAFETY: `Line` is #[repr(C)] over [Complex64; 4] and 64 bytes (no padding), so the
        // lines hold 4 · lines.len() ≥ len contiguous, initialised Complex64.
        unsafe { std::slice::from_raw_parts(self.lines.as_ptr().cast::<Complex64>(), self.len) }
    }
}

impl DerefMut for AlignedComplex {
    fn deref_mut(&mut self) -> &mut [Complex64] {
        // SAFETY: as in `deref`, and the borrow is exclusive.
        unsafe { std::slice::from_raw_parts_mut(self.lines.as_mut_ptr().cast::<Complex64>(), self.len) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_on_a_cache_line_and_holds_its_values() {
        for len in [0, 1, 3, 4, 5, 84] {
            let values: Vec<Complex64> = (0..len).map(|i| Complex64::new(i as f64, -(i as f64))).collect();
            let buffer = AlignedComplex::from_slice(&values);
            assert_eq!(buffer.as_ptr() as usize % 64, 0, "len {len}");
            assert_eq!(&buffer[..], &values[..]);
            assert!(AlignedComplex::zeros(len).iter().all(|z| *z == Complex64::new(0.0, 0.0)));
        }
    }
}
