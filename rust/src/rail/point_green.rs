//! The point receptance of one direction of the infinite rail under the moving load, from the
//! roots of K(κ) and the jump conditions at the load point s = 0.
//!
//! With K(κ) = Σ_{k=0}^{m} A_k κ^k (A_m invertible) the field equations are the ODE system
//! Σ A_k Q^{(k)}(s) = f δ(s). Its solution that vanishes far from the load is
//!
//! ```text
//!   Q(s) = Σ_{i ∈ ahead}  c_i x_i e^{κ_i s}   (s > 0, Re κ_i < 0),
//!   Q(s) = Σ_{i ∈ behind} c_i x_i e^{κ_i s}   (s < 0, Re κ_i > 0),
//! ```
//!
//! (κ_i, x_i) the eigenpairs of K. Integrating the ODE across s = 0 gives the jump conditions
//! [Q^{(j)}] = 0 for j < m − 1 and A_m [Q^{(m−1)}] = f, i.e. n·m linear equations for the n·m
//! amplitudes c_i. The point receptance is Q(0) = Σ_{ahead} c_i x_i per unit f, and the slope
//! receptance the mean of the one-sided slopes, ½ (Q'(0+) + Q'(0−)) = ½ Σ_i c_i κ_i x_i (the two
//! agree unless m = 2, where the load point is a kink of the deflection). A moving load does work on
//! the material velocity (jω − v ∂_s) Q at s = 0, which needs both.
//!
//! Roots on the imaginary axis (undamped propagating waves) are assigned by the radiation
//! condition, taken as the limit of vanishing damping: the causal response follows from
//! ω → ω − jε, which moves a root by −jε ∂κ/∂ω, so the wave belongs ahead of the load
//! (decays for s > 0) when Im ∂κ/∂ω < 0. ∂κ/∂ω = −(∂det K/∂ω)/(∂det K/∂κ) on det K(κ, ω) = 0.

use faer::linalg::solvers::Solve;
use faer::Mat;
use num_complex::Complex64;

use super::continua::Operator;
use crate::polyeig::polyeig;
use crate::{Error, Result};

/// Relative size of Re κ below which a root counts as lying on the imaginary axis. Round-off in
/// badly scaled cases (shear stiffness ×1e6) reaches ~1e-9; a genuine damping that small has the
/// same side as the radiation condition, so the rule is safe for any value ≪ 1.
const IMAGINARY_AXIS_TOLERANCE: f64 = 1e-6;

/// The matrix without row `row` and column `col`.
fn minor(a: &Mat<Complex64>, row: usize, col: usize) -> Mat<Complex64> {
    let n = a.nrows() - 1;
    Mat::from_fn(n, n, |i, j| a[(i + usize::from(i >= row), j + usize::from(j >= col))])
}

/// Determinant by Laplace expansion along the first row (the rail's operators are at most 3×3).
pub(crate) fn determinant(a: &Mat<Complex64>) -> Complex64 {
    let n = a.nrows();
    if n == 0 {
        return Complex64::new(1.0, 0.0);
    }
    (0..n).map(|j| a[(0, j)] * determinant(&minor(a, 0, j)) * if j % 2 == 0 { 1.0 } else { -1.0 }).sum()
}

/// The adjugate adj(A)_{ij} = (−1)^{i+j} det(A without row j and column i).
fn adjugate(a: &Mat<Complex64>) -> Mat<Complex64> {
    Mat::from_fn(a.nrows(), a.ncols(), |i, j| determinant(&minor(a, j, i)) * if (i + j) % 2 == 0 { 1.0 } else { -1.0 })
}

/// d(det K) along a direction dK: tr(adj(K) dK) (Jacobi's formula).
fn det_derivative(adj: &Mat<Complex64>, dk: &Mat<Complex64>) -> Complex64 {
    let n = adj.nrows();
    (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).map(|(i, j)| adj[(i, j)] * dk[(j, i)]).sum()
}

/// Whether the root κ decays ahead of the load (s > 0): Re κ < 0, or by the radiation condition
/// for a root on the imaginary axis.
fn is_ahead(op: &Operator, kappa: Complex64) -> Result<bool> {
    if kappa.re.abs() > IMAGINARY_AXIS_TOLERANCE * kappa.norm() {
        return Ok(kappa.re < 0.0);
    }
    let adj = adjugate(&op.value(kappa));
    let d_kappa = det_derivative(&adj, &op.d_kappa(kappa));
    let d_omega = det_derivative(&adj, &op.d_omega(kappa));
    let slope = -d_omega / d_kappa;
    if kappa.norm() == 0.0 || !slope.is_finite() || slope.im == 0.0 {
        return Err(Error::SingularSystem {
            what: format!("undamped rail wave with κ = {kappa} 1/m has no radiation direction (zero foundation stiffness at ω = 0?)"),
        });
    }
    Ok(slope.im < 0.0)
}

/// The response of one direction at the load point per unit load: n×n matrices, column b for
/// the unit load f = e_b.
pub(crate) struct PointResponse {
    /// Q(0), the point receptance.
    pub(crate) value: Mat<Complex64>,
    /// ½ (Q'(0+) + Q'(0−)), the mean slope ∂_s Q at the load point (per m).
    pub(crate) slope: Mat<Complex64>,
}

/// The point and slope receptances of the operator, by the jump conditions.
pub(crate) fn point_receptance(op: &Operator) -> Result<PointResponse> {
    let coeffs = op.coefficients();
    let n = op.n;
    let m = coeffs.len() - 1;
    let size = n * m;
    let pairs = polyeig(coeffs)?;
    let mut ahead = Vec::with_capacity(size);
    // Columns ±[x; κx; …; κ^{m−1}x] of the jump system, each scaled to unit norm.
    let mut v = Mat::<Complex64>::zeros(size, size);
    let mut column_norm = vec![0.0; size];
    for (col, pair) in pairs.iter().enumerate() {
        let a = is_ahead(op, pair.value)?;
        ahead.push(a);
        let sign = if a { 1.0 } else { -1.0 };
        let mut power = Complex64::new(1.0, 0.0);
        for block in 0..m {
            for r in 0..n {
                v[(block * n + r, col)] = pair.vector[r] * power * sign;
            }
            power *= pair.value;
        }
        let norm = (0..size).map(|r| v[(r, col)].norm_sqr()).sum::<f64>().sqrt();
        column_norm[col] = norm;
        for r in 0..size {
            v[(r, col)] /= norm;
        }
    }
    // Right-hand sides: the last block holds A_m⁻¹ (one column per unit load).
    let lead_inverse = coeffs[m].full_piv_lu().solve(Mat::<Complex64>::identity(n, n));
    let rhs = Mat::from_fn(size, n, |r, c| if r >= n * (m - 1) { lead_inverse[(r - n * (m - 1), c)] } else { Complex64::default() });
    let amplitudes = v.full_piv_lu().solve(&rhs);
    let mut value = Mat::<Complex64>::zeros(n, n);
    let mut slope = Mat::<Complex64>::zeros(n, n);
    for (i, pair) in pairs.iter().enumerate() {
        for a in 0..n {
            for b in 0..n {
                let term = pair.vector[a] * amplitudes[(i, b)] / column_norm[i];
                if ahead[i] {
                    value[(a, b)] += term;
                }
                slope[(a, b)] += 0.5 * term * pair.value;
            }
        }
    }
    let finite = (0..n).all(|a| (0..n).all(|b| value[(a, b)].is_finite() && slope[(a, b)].is_finite()));
    if !finite {
        return Err(Error::SingularSystem { what: "jump conditions of the rail at the load point are singular (repeated wavenumbers)".into() });
    }
    Ok(PointResponse { value, slope })
}
