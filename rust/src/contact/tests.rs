use super::*;

/// Default-like constants (98 kN, R_w0 = 0.46 m, conicity 0.15, R300 rail, cone; docs §4.7).
fn constants() -> ContactConstants {
    ContactConstants {
        normal_stiffness: 1.431e9,
        creep: [14.2e6, 12.8e6, 35.8e3, 115.0],
        static_load: 98e3,
        wheel_radius: 0.46,
        speed: 65.0,
        contact_angle: 0.15f64.atan(),
        wheel_curvature: 0.0,
        rail_curvature: 1.0 / 0.3,
    }
}

/// Deterministic pseudo-random complex matrix with entries of size `scale`.
fn filled<const R: usize, const K: usize>(seed: u64, scale: f64) -> SMatrix<C, R, K> {
    let mut x = seed;
    let mut next = move || {
        x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((x >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    SMatrix::from_fn(|_, _| C::new(next(), next()) * scale)
}

fn close(a: C, b: C, tol: f64) -> bool {
    (a - b).norm() <= tol * b.norm().max(a.norm()).max(1e-300)
}

#[test]
fn rigid_bodies_leave_the_contact_spring_and_the_rolling_kinematics() {
    // No body motion: ΔN = k_H cos δ0 C; ν1 = −C/R_w0 (excitation 3); on the cone ν2 = σ_k h'
    // = σ_k (jω/v) C (the rim-slope migration rolls across the cone); no spin; no cross-talk.
    let c = constants();
    let omega = -5.0 * c.speed / c.wheel_radius;
    let r = responses(&c, omega, &Matrix12::zeros(), &Matrix6::zeros()).unwrap();
    let (cd, sd) = (c.contact_angle.cos(), c.contact_angle.sin());
    for k in 0..2 {
        let sigma = if k == 0 { sd } else { -sd };
        assert!(close(r.quantities[0][k][k], C::new(c.normal_stiffness * cd, 0.0), 1e-14));
        assert!(close(r.quantities[1][k][k], C::new(-1.0 / c.wheel_radius, 0.0), 1e-14));
        assert!(close(r.quantities[2][k][k], C::new(0.0, sigma * omega / c.speed), 1e-14));
        assert_eq!(r.quantities[3][k][k].norm(), 0.0);
        for q in 0..4 {
            assert_eq!(r.quantities[q][k][1 - k].norm(), 0.0);
        }
    }
}

#[test]
fn a_rigid_rotation_of_the_round_wheel_about_its_axle_is_no_slip_and_no_load() {
    // u = β e_y × (−R e_z) = −R β e_x, θ = β e_y at the contact; static; rail at rest.
    let c = constants();
    for k in 0..2 {
        let (cs, sn) = turn(k, c.contact_angle);
        let t = [[1.0, 0.0, 0.0], [0.0, cs, -sn], [0.0, sn, cs]];
        let t = |i: usize, j: usize| if i / 3 == j / 3 { t[i % 3][j % 3] } else { 0.0 };
        let beta = 1e-3;
        let glob = [-c.wheel_radius * beta, 0.0, 0.0, 0.0, beta, 0.0];
        let law = c.law(k, 0.0);
        for (row, coeffs) in law.iter().enumerate() {
            let mut sum = C::new(0.0, 0.0);
            for i in 0..6 {
                let q: f64 = (0..6).map(|j| t(i, j) * glob[j]).sum();
                sum += coeffs[i] * q;
            }
            let scale = coeffs.iter().map(|z| z.norm()).fold(0.0, f64::max) * beta;
            assert!(sum.norm() <= 1e-14 * scale, "row {row} of contact {k}: {sum}");
        }
    }
}

#[test]
fn a_mirror_symmetric_wheelset_and_track_give_the_paper_symmetry() {
    // P H P = H with P = [[0, S], [S, 0]] ⇒ H_q22 = m_q H_q11, H_q21 = m_q H_q12,
    // m = (1, 1, −1, −1): ν2 and φ are odd under y → −y (right-handed contact frames).
    let c = constants();
    let a = filled::<6, 6>(1, 1e-9);
    let b = filled::<6, 6>(2, 3e-10);
    let mut h = Matrix12::zeros();
    h.fixed_view_mut::<6, 6>(0, 0).copy_from(&a);
    h.fixed_view_mut::<6, 6>(6, 6).copy_from(&mirror(&a));
    h.fixed_view_mut::<6, 6>(0, 6).copy_from(&b);
    h.fixed_view_mut::<6, 6>(6, 0).copy_from(&mirror(&b));
    let rail = filled::<6, 6>(3, 1e-9);
    let r = responses(&c, -300.0, &h, &rail).unwrap();
    for (q, m) in [1.0, 1.0, -1.0, -1.0].iter().enumerate() {
        let z = r.quantities[q];
        assert!(close(z[1][1], z[0][0] * *m, 1e-12), "q = {q}: {} vs {}", z[1][1], z[0][0]);
        assert!(close(z[1][0], z[0][1] * *m, 1e-12), "q = {q}: {} vs {}", z[1][0], z[0][1]);
    }
}

#[test]
fn a_stiff_contact_spring_makes_the_wheel_follow_the_rail_plus_the_rim() {
    // k_H → ∞: u_n,w − u_n,r → cos δ0 C at the excited contact, 0 at the other; the error is
    // O(1/(k_H |H|)) ~ 1e-8 with k_H = 1e17 N/m and receptances ~ 1e-9 m/N.
    let mut c = constants();
    c.normal_stiffness = 1e17;
    let h = filled::<12, 12>(4, 1e-9);
    let rail = filled::<6, 6>(5, 1e-9);
    let sys = assemble(&c, -400.0, &h, &rail).unwrap();
    let r = sys.solve(-400.0).unwrap();
    let rel = sys.wheel * r.loads - sys.rail * r.loads;
    for k in 0..2 {
        for j in 0..2 {
            let want = if k == j { c.contact_angle.cos() } else { 0.0 };
            assert!((rel[(6 * k + 2, j)] - want).norm() < 1e-6, "{k}{j}: {}", rel[(6 * k + 2, j)]);
        }
    }
}

#[test]
fn singular_systems_are_errors_not_nan() {
    let f: Matrix12 = filled(6, 1.0);
    let mut m = Mat::<C>::from_fn(12, 12, |i, j| f[(i, j)]);
    for j in 0..12 {
        m[(11, j)] = m[(3, j)] * 2.0; // rank 11
    }
    assert!(matches!(checked_lu(m.as_ref(), "test"), Err(Error::SingularSystem { .. })));
    assert!(checked_lu(Mat::<C>::identity(12, 12).as_ref(), "test").is_ok());
}

#[test]
fn bad_constants_name_the_field() {
    let mut c = constants();
    c.rail_curvature = 0.0;
    let e = c.validate().unwrap_err();
    assert!(e.to_string().contains("rail_curvature"));
    let mut c = constants();
    c.creep[2] = f64::NAN;
    assert!(c.validate().unwrap_err().to_string().contains("f23"));
}

