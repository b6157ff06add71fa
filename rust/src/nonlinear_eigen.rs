//! Roots of a nonlinear eigenvalue problem det M(s) = 0 for an analytic matrix function M(s)
//! (e.g. the coupled contact system of [`crate::contact`] at complex frequency), by Newton's
//! method on det M with deflation of the roots already found:
//!
//! ```text
//!   f(s) = det M(s) / Π_i (s − s_i),   f'/f = tr(M⁻¹ M') − Σ_i 1/(s − s_i),   s ← s − f/f'.
//! ```
//!
//! M' is a central difference (M is analytic). Each root is reported with the smallest singular
//! value of M at it relative to the largest, so callers can check that it is a root.

use faer::linalg::solvers::Solve;
use faer::Mat;
use num_complex::Complex64 as C;

use crate::{Error, Result};

/// One root and its certificate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Root {
    /// The root s (same unit as the argument of M).
    pub s: C,
    /// σ_min(M(s)) / σ_max(M(s)).
    pub relative_singular_value: f64,
    /// Newton steps taken.
    pub iterations: usize,
}

/// Newton iteration options.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Converged when |Δs| ≤ tol · max(|s|, 1).
    pub tol: f64,
    /// Most Newton steps per seed.
    pub max_iterations: usize,
    /// A limit s may not leave: |s − seed| ≤ max_shift (once all roots nearby are deflated,
    /// Newton runs away to infinity).
    pub max_shift: f64,
    /// Accepted only if σ_min/σ_max of M at the limit is at most this.
    pub max_singular_value: f64,
}

impl Default for Options {
    fn default() -> Self {
        Options { tol: 1e-12, max_iterations: 60, max_shift: f64::INFINITY, max_singular_value: 1e-8 }
    }
}

/// σ_min / σ_max of a square matrix (faer's SVD).
pub fn relative_singular_value(m: &Mat<C>) -> Result<f64> {
    let sv = m.singular_values().map_err(|e| Error::NoConvergence { what: format!("singular values: {e:?}") })?;
    match (sv.first(), sv.last()) {
        (Some(&hi), Some(&lo)) if hi > 0.0 => Ok(lo / hi),
        _ => Err(Error::invalid("matrix", "zero or empty", "has no relative singular value")),
    }
}

/// The logarithmic derivative of det M at s, tr(M⁻¹ M'), or `None` where M is exactly singular.
fn log_derivative(m: &impl Fn(C) -> Result<Mat<C>>, s: C) -> Result<Option<C>> {
    let h = 1e-6 * s.norm().max(1.0);
    let (hi, lo) = (m(s + h)?, m(s - h)?);
    let d = Mat::<C>::from_fn(hi.nrows(), hi.ncols(), |i, j| (hi[(i, j)] - lo[(i, j)]) * (0.5 / h));
    let x = m(s)?.partial_piv_lu().solve(&d);
    let tr: C = (0..x.nrows()).map(|i| x[(i, i)]).sum();
    Ok(tr.is_finite().then_some(tr))
}

/// Newton with deflation from each seed; roots closer than `100 tol` to an earlier one are
/// dropped. A seed whose iteration does not converge, leaves `max_shift` or ends where M is not
/// singular to `max_singular_value` is skipped (their count is returned).
pub fn roots(m: impl Fn(C) -> Result<Mat<C>>, seeds: &[C], opts: Options) -> Result<(Vec<Root>, usize)> {
    let mut found: Vec<Root> = Vec::new();
    let mut failed = 0;
    for &seed in seeds {
        if !seed.is_finite() {
            return Err(Error::invalid("seed", seed, "must be finite"));
        }
        let mut s = seed;
        let mut converged = None;
        for it in 1..=opts.max_iterations {
            let step = match log_derivative(&m, s)? {
                None => C::new(0.0, 0.0),
                Some(tr) => {
                    let g = tr - found.iter().map(|r| C::new(1.0, 0.0) / (s - r.s)).sum::<C>();
                    C::new(1.0, 0.0) / g
                }
            };
            s -= step;
            if !(step.is_finite() && s.is_finite()) {
                break;
            }
            if step.norm() <= opts.tol * s.norm().max(1.0) {
                converged = Some(it);
                break;
            }
        }
        let fresh = found.iter().all(|r| (r.s - s).norm() > 100.0 * opts.tol * s.norm().max(1.0));
        match converged {
            Some(_) if !fresh => {}
            Some(iterations) if (s - seed).norm() <= opts.max_shift => {
                let m_s = m(s)?;
                let finite = (0..m_s.nrows()).all(|i| (0..m_s.ncols()).all(|j| m_s[(i, j)].is_finite()));
                let sv = if finite { relative_singular_value(&m_s)? } else { f64::INFINITY };
                if sv <= opts.max_singular_value {
                    found.push(Root { s, relative_singular_value: sv, iterations });
                } else {
                    failed += 1;
                }
            }
            _ => failed += 1,
        }
    }
    Ok((found, failed))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two equal masses m, dampers c to ground, springs k to ground and k between them:
    /// M(s) = [[m s² + c s + 2k, −k], [−k, m s² + c s + 2k]]; the modes are m s² + c s + k = 0
    /// (in phase) and m s² + c s + 3k = 0 (out of phase).
    fn two_masses(s: C) -> Result<Mat<C>> {
        let (m, c, k) = (2.0, 0.3, 50.0);
        let d = s * s * m + s * c + 2.0 * k;
        Ok(Mat::from_fn(2, 2, |i, j| if i == j { d } else { C::new(-k, 0.0) }))
    }

    fn exact() -> Vec<C> {
        let (m, c, k) = (2.0f64, 0.3, 50.0);
        let mut out = Vec::new();
        for kk in [k, 3.0 * k] {
            let re = -c / (2.0 * m);
            let im = (kk / m - re * re).sqrt();
            out.extend([C::new(re, im), C::new(re, -im)]);
        }
        out
    }

    #[test]
    fn finds_the_closed_form_roots_with_deflation() {
        // Seeds all near the first root: deflation must still deliver all four.
        let seeds = [C::new(0.0, 5.0), C::new(0.0, 5.1), C::new(0.0, -5.0), C::new(0.1, 5.0), C::new(0.0, 8.0), C::new(0.0, -8.0)];
        let (found, _) = roots(two_masses, &seeds, Options::default()).unwrap();
        assert_eq!(found.len(), 4, "{found:?}");
        for want in exact() {
            let got = found.iter().min_by(|a, b| (a.s - want).norm().total_cmp(&(b.s - want).norm())).unwrap();
            assert!((got.s - want).norm() < 1e-10 * want.norm(), "{} vs {want}", got.s);
            assert!(got.relative_singular_value < 1e-12);
        }
    }

    #[test]
    fn a_non_finite_seed_is_an_input_error() {
        assert!(roots(two_masses, &[C::new(f64::NAN, 0.0)], Options::default()).is_err());
    }
}
