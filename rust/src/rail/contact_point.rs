//! From the rail's axes to the wheel/rail contact point on the running surface.
//!
//! The bar and the vertical beam refer to the centroid, the lateral beam and the torsional bar to
//! the shear centre (free torsion turns the section about it). The contact point P sits on the rail
//! head, laterally centred, a height h_c above the centroid and h_s = h_c + e above the shear
//! centre (e = depth of the shear centre below the centroid). The section is rigid in its plane,
//! so with rotations (α, β, γ) about (x, y, z):
//!
//! ```text
//!   u_P = u + h_c β,   v_P = v − h_s α,   w_P = w,   (α, β, γ)_P = (α, β, γ),
//! ```
//!
//! i.e. q_P = T q_axes, and by virtual work the loads at P act on the axes as Tᵀ F_P (a lateral
//! force F_y at P twists the rail by −h_s F_y; a longitudinal force bends it by h_c F_x). The
//! receptance at P is therefore R_P = T R_axes Tᵀ.

use num_complex::Complex64;

/// A 6×6 complex matrix in the DOF order (u, v, w, α, β, γ).
pub type Matrix6 = [[Complex64; 6]; 6];

/// R_P = T R Tᵀ for the lever arms `head_height` h_c and `shear_centre_height` h_s (m).
pub(crate) fn to_contact_point(r: &Matrix6, head_height: f64, shear_centre_height: f64) -> Matrix6 {
    let mut t = [[0.0; 6]; 6];
    for (i, row) in t.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    t[0][4] = head_height; // u_P = u + h_c β
    t[1][3] = -shear_centre_height; // v_P = v − h_s α
    let mut tr = [[Complex64::default(); 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            tr[i][j] = (0..6).map(|k| r[i][k] * t[j][k]).sum(); // (R Tᵀ)_{ij}
        }
    }
    let mut out = [[Complex64::default(); 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            out[i][j] = (0..6).map(|k| tr[k][j] * t[i][k]).sum();
        }
    }
    out
}
