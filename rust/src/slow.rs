//! The slow-time model (paper §2.2, eqs. 6–15; SPEC §3): evolution of the Fourier coefficients
//! C[k][n] of the rim height (m) and D[k][n] of the wear function ν (m/J) of wheels k = 1, 2.
//!
//! With q_k(φ) = Σ_{n≠0} Σ_j H_qkj(n) C[j][n] e^{jnφ} for q ∈ {F, v1, v2, φ}:
//!   P_k = K_P (C11 v1_k² + C22 v2_k² + ab C33 (φ0_k + φ_k)²)         (eq. 7, W)
//!   ∂h_k/∂τ = −ν_k · (m_c ⋆ P_k)                                      (eq. 11, m/s)
//!   ∂ν_k/∂τ = −(ν_k − ν_w0) · n_ww · (m_c ⋆ (P_static + F̃_k))          (eq. 12, m/(J s))
//! projected onto e^{jmφ}, |m| ≤ N. The products are formed exactly on the Fourier coefficients
//! (discrete convolutions): P_k has harmonics up to 2N, all kept before multiplying by ν_k.
//!
//! State layout (complex, length 4(N+1)): C[1][0..=N], C[2][0..=N], D[1][0..=N], D[2][0..=N].
//! Negative harmonics are the complex conjugates and are not stored.

use num_complex::Complex64;

use crate::bspline::PatchWeight;
use crate::error::{require_finite, require_non_negative, require_positive, Error, Result};
use crate::rk45::OdeSystem;

/// The response quantities of the transfer table, in its storage order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Vertical contact force, N per metre of rim-height coefficient.
    Force = 0,
    /// Longitudinal creepage, per metre.
    Longitudinal = 1,
    /// Lateral creepage, per metre.
    Lateral = 2,
    /// Spin creepage, 1/m per metre.
    Spin = 3,
}

/// Transfer coefficients H_qkj(n), n = 1..=N: the amplitude of q at contact k per unit C[j][n].
#[derive(Debug, Clone)]
pub struct TransferTable {
    n_max: usize,
    /// Index: ((q · 2 + k) · 2 + j) · N + (n − 1), k and j zero-based.
    values: Vec<Complex64>,
}

impl TransferTable {
    /// A table from `values` laid out as [q][k][j][n−1] (q in [`Quantity`] order), length 16·N.
    pub fn new(n_max: usize, values: Vec<Complex64>) -> Result<Self> {
        if n_max == 0 {
            return Err(Error::invalid("N", n_max, "must be at least 1"));
        }
        if values.len() != 16 * n_max {
            return Err(Error::invalid("transfer", format!("{} values", values.len()), format!("must hold 16 N = {} values", 16 * n_max)));
        }
        if values.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(Error::invalid("transfer", "non-finite coefficient", "must be finite"));
        }
        Ok(TransferTable { n_max, values })
    }

    /// Highest harmonic N.
    pub fn n_max(&self) -> usize {
        self.n_max
    }

    /// H_qkj(n) for n in 1..=N (k, j zero-based).
    pub fn get(&self, q: Quantity, k: usize, j: usize, n: usize) -> Complex64 {
        self.values[((q as usize * 2 + k) * 2 + j) * self.n_max + n - 1]
    }
}

/// Every coefficient of the slow-time model (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlowCoefficients {
    /// K_P = G a_c b_c v / (2π), W.
    pub power_scale: f64,
    /// Kalker's C11, C22, C33 (dimensionless).
    pub c11: f64,
    pub c22: f64,
    pub c33: f64,
    /// a_c b_c, m².
    pub ab: f64,
    /// Constant conicity spin φ0_k = ±α_wc / R_w0 of wheels 1 and 2, 1/m.
    pub spin0: [f64; 2],
    /// Static wheel load P, N.
    pub static_load: f64,
    /// Hardening rate n_ww, 1/(N s).
    pub n_ww: f64,
    /// Saturation value ν_w0 of the wear function, m/J.
    pub nu_w0: f64,
}

impl SlowCoefficients {
    /// Checks every coefficient's domain, naming the offending field.
    pub fn validate(&self) -> Result<()> {
        require_non_negative("power_scale", self.power_scale)?;
        require_non_negative("C11", self.c11)?;
        require_non_negative("C22", self.c22)?;
        require_non_negative("C33", self.c33)?;
        require_non_negative("ab", self.ab)?;
        require_finite("spin0[0]", self.spin0[0])?;
        require_finite("spin0[1]", self.spin0[1])?;
        require_positive("static_load", self.static_load)?;
        require_non_negative("n_ww", self.n_ww)?;
        require_non_negative("nu_w0", self.nu_w0)?;
        Ok(())
    }
}

/// The right-hand side of eqs. 14–15, ready to integrate.
#[derive(Debug, Clone)]
pub struct SlowModel {
    n: usize,
    transfer: TransferTable,
    coeff: SlowCoefficients,
    /// M_c(m) for m = 0..=2N.
    weight: Vec<f64>,
    scratch: Scratch,
}

/// A complex sequence in split storage (real and imaginary parts apart), so that the loops
/// below vectorise.
#[derive(Debug, Clone, Default)]
struct Split {
    re: Vec<f64>,
    im: Vec<f64>,
}

impl Split {
    fn zeros(len: usize) -> Self {
        Split { re: vec![0.0; len], im: vec![0.0; len] }
    }

    fn set(&mut self, i: usize, z: Complex64) {
        self.re[i] = z.re;
        self.im[i] = z.im;
    }

    fn get(&self, i: usize) -> Complex64 {
        Complex64::new(self.re[i], self.im[i])
    }

    fn clear(&mut self) {
        self.re.fill(0.0);
        self.im.fill(0.0);
    }

    /// Two-sided spectrum (index m + N, length 2N+1) of a real signal: `mean` at m = 0 and
    /// c(m), conj(c(m)) at ±m for m = 1..=N.
    fn fill_two_sided(&mut self, n: usize, mean: Complex64, positive: impl Fn(usize) -> Complex64) {
        self.set(n, mean);
        for m in 1..=n {
            let c = positive(m);
            self.set(n + m, c);
            self.set(n - m, c.conj());
        }
    }

    /// `self[at + i] += z · x[from + i]` for i in 0..len (complex AXPY; each element is updated
    /// on its own, so the loop vectorises without reordering any sum).
    #[inline(always)]
    fn axpy(&mut self, at: usize, z: Complex64, x: &Split, from: usize, len: usize) {
        let (yr, yi) = (&mut self.re[at..at + len], &mut self.im[at..at + len]);
        let (xr, xi) = (&x.re[from..from + len], &x.im[from..from + len]);
        for (((yr, yi), xr), xi) in yr.iter_mut().zip(yi.iter_mut()).zip(xr).zip(xi) {
            *yr += z.re * xr - z.im * xi;
            *yi += z.re * xi + z.im * xr;
        }
    }
}

impl Split {
    /// `self[at + i] += Σ_q z[q] · x[q][from + i]` for i in 0..len: three AXPYs in one pass.
    #[inline(always)]
    fn axpy3(&mut self, at: usize, z: [Complex64; 3], x: &[Split; 3], from: usize, len: usize) {
        let (yr, yi) = (&mut self.re[at..at + len], &mut self.im[at..at + len]);
        let r = |q: usize| (&x[q].re[from..from + len], &x[q].im[from..from + len]);
        let ((ar, ai), (br, bi), (cr, ci)) = (r(0), r(1), r(2));
        for k in 0..len {
            yr[k] += (z[0].re * ar[k] - z[0].im * ai[k]) + (z[1].re * br[k] - z[1].im * bi[k]) + (z[2].re * cr[k] - z[2].im * ci[k]);
            yi[k] += (z[0].re * ai[k] + z[0].im * ar[k]) + (z[1].re * bi[k] + z[1].im * br[k]) + (z[2].re * ci[k] + z[2].im * cr[k]);
        }
    }
}

impl SlowModel {
    /// A model with harmonics up to N = `transfer.n_max()`, contact-patch `weight`, `coeff`.
    pub fn new(transfer: TransferTable, coeff: SlowCoefficients, weight: PatchWeight) -> Result<Self> {
        coeff.validate()?;
        let n = transfer.n_max();
        let weight = (0..=2 * n).map(|m| weight.fourier(m as f64)).collect();
        Ok(SlowModel { n, transfer, coeff, weight, scratch: Scratch::new(n) })
    }

    /// Highest harmonic N.
    pub fn n_max(&self) -> usize {
        self.n
    }

    /// The Fourier coefficient n = `m` ≥ 1 of q at contact k for rim heights `c` = [C1, C2].
    fn response(&self, q: Quantity, k: usize, c: [&[Complex64]; 2], m: usize) -> Complex64 {
        self.transfer.get(q, k, 0, m) * c[0][m] + self.transfer.get(q, k, 1, m) * c[1][m]
    }

    /// dC_k and dD_k of wheel `k` (zero-based) into `dc`, `dd` (length N+1 each).
    ///
    /// The three discrete convolutions run as AXPY updates over two-sided spectra (index m + N):
    ///   P[i + j − 2N] += w_q q[i] q[j]                 for |i − N|, |j − N| ≤ N   (eq. 7)
    ///                                                   (pairs i < j once, doubled)
    ///   dC[m] −= ν[i] W[m + 3N − i]                   W two-sided to ±2N        (eq. 11)
    ///   dD[m] −= (ν − ν_w0)[i] G[m + 2N − i]          G = n_ww M_c F, |p| ≤ N   (eq. 12)
    #[inline(always)]
    fn wheel_rhs(&self, k: usize, c: [&[Complex64]; 2], d: &[Complex64], dc: &mut [Complex64], dd: &mut [Complex64], s: &mut Scratch) {
        let n = self.n;
        let len = 2 * n + 1;
        let zero = Complex64::new(0.0, 0.0);
        let co = &self.coeff;
        s.q[0].fill_two_sided(n, zero, |m| self.response(Quantity::Longitudinal, k, c, m));
        s.q[1].fill_two_sided(n, zero, |m| self.response(Quantity::Lateral, k, c, m));
        s.q[2].fill_two_sided(n, Complex64::new(co.spin0[k], 0.0), |m| self.response(Quantity::Spin, k, c, m));
        let scales = [co.power_scale * co.c11, co.power_scale * co.c22, co.power_scale * co.ab * co.c33];

        // Frictional power P(p), p = 0..=2N (index p): only outputs p ≥ 0 are formed, and each
        // pair i < j (the same product as j, i) once, doubled; the diagonal i = j once.
        s.power.clear();
        for i in 0..len {
            let j0 = i.max(2 * n - i);
            let z: [Complex64; 3] = std::array::from_fn(|q| s.q[q].get(i) * scales[q]);
            if j0 == i {
                let diagonal = (0..3).map(|q| z[q] * s.q[q].get(i)).sum::<Complex64>();
                s.power.re[2 * i - 2 * n] += diagonal.re;
                s.power.im[2 * i - 2 * n] += diagonal.im;
            }
            let first = j0.max(i + 1);
            if first < len {
                s.power.axpy3(first + i - 2 * n, [z[0] * 2.0, z[1] * 2.0, z[2] * 2.0], &s.q, first, len - first);
            }
        }
        // Weighted, two-sided to ±2N (index p + 2N): W(−p) = conj W(p).
        for p in 0..=2 * n {
            let w = s.power.get(p) * self.weight[p];
            s.weighted.set(2 * n + p, w);
            s.weighted.set(2 * n - p, w.conj());
        }

        s.nu.fill_two_sided(n, d[0], |m| d[m]);
        s.rate.clear();
        for i in 0..len {
            s.rate.axpy(0, s.nu.get(i), &s.weighted, 3 * n - i, n + 1);
        }
        for m in 0..=n {
            dc[m] = -s.rate.get(m);
        }

        // Hardening: the load G(p) = n_ww M_c(p) F(p), F(0) = P_static (index p + N).
        s.load.fill_two_sided(n, Complex64::new(co.static_load, 0.0), |m| self.response(Quantity::Force, k, c, m));
        for p in 0..len {
            let scale = co.n_ww * self.weight[(p as isize - n as isize).unsigned_abs()];
            s.load.re[p] *= scale;
            s.load.im[p] *= scale;
        }
        s.nu.re[n] -= co.nu_w0;
        s.rate.clear();
        for i in 0..len {
            // m from 0 to min(N, i) (so that the load index m + 2N − i ≤ 2N).
            let count = i.min(n) + 1;
            s.rate.axpy(0, s.nu.get(i), &s.load, 2 * n - i, count);
        }
        for m in 0..=n {
            dd[m] = -s.rate.get(m);
        }
    }

    /// Both wheels' derivatives; inlined into each instruction-set variant of [`OdeSystem::rhs`].
    #[inline(always)]
    fn both_wheels(&mut self, y: &[Complex64], dy: &mut [Complex64]) {
        let w = self.n + 1;
        let c = [&y[0..w], &y[w..2 * w]];
        let mut scratch = std::mem::take(&mut self.scratch);
        let (dc, dd) = dy.split_at_mut(2 * w);
        let (dc1, dc2) = dc.split_at_mut(w);
        let (dd1, dd2) = dd.split_at_mut(w);
        self.wheel_rhs(0, c, &y[2 * w..3 * w], dc1, dd1, &mut scratch);
        self.wheel_rhs(1, c, &y[3 * w..4 * w], dc2, dd2, &mut scratch);
        self.scratch = scratch;
    }

    /// The same computation compiled for AVX2 (4-wide vectors); chosen at run time.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn both_wheels_avx2(&mut self, y: &[Complex64], dy: &mut [Complex64]) {
        self.both_wheels(y, dy)
    }
}

/// Work arrays of one right-hand-side evaluation.
#[derive(Debug, Clone, Default)]
struct Scratch {
    /// Two-sided spectra of v1, v2, φ (index m + N).
    q: [Split; 3],
    /// Frictional power P(p), p = 0..=2N.
    power: Split,
    /// Weighted power, two-sided to ±2N (length 4N+1).
    weighted: Split,
    /// Wear function (then ν − ν_w0), two-sided.
    nu: Split,
    /// Hardening load, two-sided.
    load: Split,
    /// Accumulated projections, m = 0..=N.
    rate: Split,
}

impl Scratch {
    fn new(n: usize) -> Self {
        let two_sided = || Split::zeros(2 * n + 1);
        Scratch {
            q: [two_sided(), two_sided(), two_sided()],
            power: two_sided(),
            weighted: Split::zeros(4 * n + 1),
            nu: two_sided(),
            load: two_sided(),
            rate: Split::zeros(n + 1),
        }
    }
}

impl OdeSystem for SlowModel {
    fn dim(&self) -> usize {
        4 * (self.n + 1)
    }

    fn rhs(&mut self, _t: f64, y: &[Complex64], dy: &mut [Complex64]) {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, the only feature the variant was compiled for.
            return unsafe { self.both_wheels_avx2(y, dy) };
        }
        self.both_wheels(y, dy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rk45::{Options, Rk45};

    fn coefficients() -> SlowCoefficients {
        SlowCoefficients {
            power_scale: 80.77e9 * 3.86e-5 * 65.0 / (2.0 * std::f64::consts::PI),
            c11: 4.62,
            c22: 4.18,
            c33: 0.99,
            ab: 3.86e-5,
            spin0: [0.15 / 0.46, -0.15 / 0.46],
            static_load: 98e3,
            n_ww: 6.6e-12,
            nu_w0: 1.0e-11,
        }
    }

    fn table(n: usize, seed: u64) -> TransferTable {
        // A deterministic pseudo-random table (xorshift), magnitudes like creepage per metre.
        let mut s = seed;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s as f64 / u64::MAX as f64) - 0.5
        };
        let values = (0..16 * n).map(|i| Complex64::new(next(), next()) * if i < 4 * n { 1e9 } else { 1.0 }).collect();
        TransferTable::new(n, values).unwrap()
    }

    #[test]
    fn zero_transfer_gives_the_closed_form_saturation() {
        // With H = 0 the force is P and the power is the constant spin's: eq. 12 has the closed
        // form ν(τ) = ν_w0 + (ν(0) − ν_w0) e^{−n_ww P τ}, and C0 falls by −∫ ν P_spin dτ.
        let n = 3;
        let co = coefficients();
        let model = SlowModel::new(TransferTable::new(n, vec![Complex64::new(0.0, 0.0); 16 * n]).unwrap(), co, PatchWeight::new(4, 0.0156).unwrap()).unwrap();
        let nu0 = 2.0e-11;
        let mut y0 = vec![Complex64::new(0.0, 0.0); 4 * (n + 1)];
        y0[2 * (n + 1)] = Complex64::new(nu0, 0.0);
        y0[3 * (n + 1)] = Complex64::new(nu0, 0.0);
        let tau = 3.0e6;
        let opts = Options { rtol: 1e-10, atol: vec![1e-20; y0.len()], max_step: f64::INFINITY, max_steps: 100_000 };
        let mut s = Rk45::new(model, 0.0, y0, tau, opts).unwrap();
        let mut out = vec![Complex64::new(0.0, 0.0); 4 * (n + 1)];
        s.advance_to(tau, &mut out).unwrap();
        let rate = co.n_ww * co.static_load;
        let nu = co.nu_w0 + (nu0 - co.nu_w0) * (-rate * tau).exp();
        let p_spin = co.power_scale * co.ab * co.c33 * co.spin0[0].powi(2);
        let wear = p_spin * (co.nu_w0 * tau + (nu0 - co.nu_w0) * (1.0 - (-rate * tau).exp()) / rate);
        for k in 0..2 {
            let d0 = out[(2 + k) * (n + 1)];
            assert!((d0.re - nu).abs() < 1e-8 * nu, "wheel {k}: {} vs {nu}", d0.re);
            assert!((out[k * (n + 1)].re + wear).abs() < 1e-8 * wear);
            for m in 1..=n {
                assert_eq!(out[k * (n + 1) + m], Complex64::new(0.0, 0.0));
            }
        }
    }

    #[test]
    fn real_state_stays_real_in_mean() {
        // The n = 0 derivatives of a real profile are real (conjugate symmetry of the projection).
        let n = 5;
        let mut model = SlowModel::new(table(n, 7), coefficients(), PatchWeight::new(4, 0.0156).unwrap()).unwrap();
        let mut y = vec![Complex64::new(0.0, 0.0); 4 * (n + 1)];
        for m in 1..=n {
            y[m] = Complex64::new(1e-5 / m as f64, 2e-6);
            y[n + 1 + m] = Complex64::new(-3e-6, 1e-5 / m as f64);
            y[2 * (n + 1) + m] = Complex64::new(1e-12, -3e-13);
        }
        y[2 * (n + 1)] = Complex64::new(2e-11, 0.0);
        y[3 * (n + 1)] = Complex64::new(2e-11, 0.0);
        let mut dy = vec![Complex64::new(0.0, 0.0); y.len()];
        model.rhs(0.0, &y, &mut dy);
        for block in 0..4 {
            let d0 = dy[block * (n + 1)];
            assert!(d0.im.abs() <= 1e-14 * d0.norm(), "block {block}: {d0}");
        }
        assert!(dy[0].re < 0.0, "mean wear must remove material");
    }

    #[test]
    fn bad_coefficients_name_the_field() {
        let mut co = coefficients();
        co.static_load = -1.0;
        let err = SlowModel::new(table(2, 3), co, PatchWeight::new(4, 0.01).unwrap()).unwrap_err();
        assert!(err.to_string().starts_with("static_load = -1"), "{err}");
        assert!(TransferTable::new(2, vec![Complex64::new(0.0, 0.0); 31]).is_err());
    }
}
