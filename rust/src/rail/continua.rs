//! The rail's one-dimensional continua in the moving frame, as operators K(κ) with
//! K(κ) Q̂ = f̂ for a field Q̂ e^{κs} and loads per unit length f̂ (see [`super::moving_frame`]).
//!
//! Timoshenko beam (deflection W, cross-section rotation Ψ with Ψ ≈ ∂W/∂x, bending stiffness EI,
//! shear stiffness κ_s G A, mass m = ρA, rotary inertia J = ρI, Winkler foundation k + b ∂_t
//! acting on W):
//!
//! ```text
//!   m ∂²_t W − ∂_x [κ_s G A μ (∂_x W − Ψ)] + (k + b ∂_t) W = q
//!   J ∂²_t Ψ − ∂_x [EI μ ∂_x Ψ] − κ_s G A μ (∂_x W − Ψ)   = m_Ψ
//! ```
//!
//! Rod (bar in extension with EA, or torsional bar with GJ; inertia m = ρA or ρI_p):
//! `m ∂²_t U − ∂_x [S μ ∂_x U] + (k + b ∂_t) U = q`.
//!
//! Material damping multiplies every modulus by μ = 1 + η ∂_t|_x; all coefficients are constant
//! along the rail, so the operators commute and ∂_t → p, ∂_x → κ.

use faer::Mat;
use num_complex::Complex64;

use super::moving_frame::{Dual, Poly, Symbols};

/// A Winkler foundation per unit rail length: stiffness k and viscous damping b, acting on the
/// direction's displacement (N/m² and N s/m², or N m/(rad m) and N m s/(rad m) in torsion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foundation {
    /// Stiffness per unit length.
    pub stiffness: f64,
    /// Viscous damping per unit length.
    pub damping: f64,
}

/// A square matrix of [`Dual`] polynomials in κ: the operator K(κ) of one direction.
#[derive(Debug, Clone)]
pub(crate) struct Operator {
    /// Matrix size (1 for a rod, 2 for a beam).
    pub(crate) n: usize,
    /// Entries, row-major.
    entries: Vec<Dual>,
}

/// Complex n×n matrix from a function of (row, col).
fn matrix(n: usize, f: impl Fn(usize, usize) -> Complex64) -> Mat<Complex64> {
    Mat::from_fn(n, n, f)
}

/// Evaluates a polynomial at κ (Horner).
fn eval(p: &Poly, kappa: Complex64) -> Complex64 {
    p.0.iter().rev().fold(Complex64::default(), |acc, c| acc * kappa + c)
}

/// Evaluates the κ-derivative of a polynomial at κ.
fn eval_derivative(p: &Poly, kappa: Complex64) -> Complex64 {
    p.0.iter().enumerate().skip(1).rev().fold(Complex64::default(), |acc, (k, c)| acc * kappa + c * k as f64)
}

impl Operator {
    /// Coefficient matrices A_0 … A_m of K(κ) = Σ A_k κ^k; trailing coefficients that vanish
    /// identically (η v = 0 or v = 0 lower the degree) are dropped.
    pub(crate) fn coefficients(&self) -> Vec<Mat<Complex64>> {
        let n = self.n;
        let len = self.entries.iter().map(|e| e.value.len()).max().unwrap_or(1);
        let mut coeffs: Vec<Mat<Complex64>> =
            (0..len).map(|k| matrix(n, |i, j| self.entries[i * n + j].value.coeff(k))).collect();
        while coeffs.len() > 1 && coeffs.last().is_some_and(|a| (0..n * n).all(|c| a[(c / n, c % n)] == Complex64::default())) {
            coeffs.pop();
        }
        coeffs
    }

    /// K(κ).
    pub(crate) fn value(&self, kappa: Complex64) -> Mat<Complex64> {
        matrix(self.n, |i, j| eval(&self.entries[i * self.n + j].value, kappa))
    }

    /// ∂K/∂κ at κ.
    pub(crate) fn d_kappa(&self, kappa: Complex64) -> Mat<Complex64> {
        matrix(self.n, |i, j| eval_derivative(&self.entries[i * self.n + j].value, kappa))
    }

    /// ∂K/∂ω at κ (fixed κ).
    pub(crate) fn d_omega(&self, kappa: Complex64) -> Mat<Complex64> {
        matrix(self.n, |i, j| eval(&self.entries[i * self.n + j].d_omega, kappa))
    }
}

/// Inertia, foundation and the common factor m p² + k + b p of both operators.
fn inertia_and_foundation(s: &Symbols, mass: f64, foundation: Foundation) -> Dual {
    let p2 = &s.p * &s.p;
    &(&(&p2 * mass) + &Dual::real(foundation.stiffness)) + &(&s.p * foundation.damping)
}

/// The rod operator K = m p² + k + b p − S μ κ² (bar: S = EA, m = ρA; torsion: S = GJ, m = ρI_p).
pub(crate) fn rod(s: &Symbols, stiffness: f64, mass: f64, foundation: Foundation) -> Operator {
    let k2 = &s.kappa * &s.kappa;
    let elastic = &(&s.mu * &k2) * stiffness;
    Operator { n: 1, entries: vec![&inertia_and_foundation(s, mass, foundation) - &elastic] }
}

/// The Timoshenko beam operator on unknowns (W, Ψ) and loads (q, m_Ψ).
pub(crate) fn timoshenko_beam(
    s: &Symbols,
    bending_stiffness: f64,
    shear_stiffness: f64,
    mass: f64,
    rotary_inertia: f64,
    foundation: Foundation,
) -> Operator {
    let k2 = &s.kappa * &s.kappa;
    let shear = &s.mu * shear_stiffness; // κ_s G A μ
    let k11 = &inertia_and_foundation(s, mass, foundation) - &(&shear * &k2);
    let k12 = &shear * &s.kappa;
    let k21 = -&k12;
    let rotary = &(&s.p * &s.p) * rotary_inertia;
    let k22 = &(&rotary - &(&(&s.mu * &k2) * bending_stiffness)) + &shear;
    Operator { n: 2, entries: vec![k11, k12, k21, k22] }
}
