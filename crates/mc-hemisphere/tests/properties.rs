//! Property tests: random u, random cone apertures and lobe exponents, in f32 and f64. The same
//! contract on every fixed warp of xtask's catalogue is `fixed_warps_keep_the_contract` in
//! `xtask/src/catalogue/warp_checks.rs`.

mod common;

use common::*;
use mc_core::{Float, Sampler, Vector3};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, Frame, PolarDisk, UniformCone,
};
use proptest::prelude::*;

fn unit<F: Float>(bits: u64) -> F {
    F::from_canonical_u64(bits)
}

/// [`common::contract`] as a property.
fn contract<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3> + ?Sized>(
    warp: &S,
    domain: Domain,
    u: [F; 2],
    pdf_rel_tol: f64,
    polar: bool,
) -> Result<(), TestCaseError> {
    common::contract(warp, domain, u, pdf_rel_tol, polar).map_err(TestCaseError::fail)
}

fn cone_case<F: Float>(cos_bits: u64, angle_bits: u64, u: [u64; 2]) -> Result<(), TestCaseError> {
    // cos θmax uniform in [−1, 1) and a log-uniform half-angle in [1e-6, π].
    let c = F::from_f64(2.0 * unit::<f64>(cos_bits) - 1.0);
    let theta = F::from_f64(1e-6 * (core::f64::consts::PI / 1e-6).powf(unit::<f64>(angle_bits)));
    let u = [unit::<F>(u[0]), unit::<F>(u[1])];
    for cone in [
        UniformCone::new(c).unwrap(),
        UniformCone::from_half_angle(theta).unwrap(),
    ] {
        let d = cone.one_minus_cos_theta_max();
        prop_assert!(d > F::ZERO && d <= F::TWO);
        prop_assert_eq!(cone.pdf(cone.sample(u)), cone.density());
        contract(&cone, Domain::Cone(d.into_f64()), u, 0.0, true)?;
    }
    Ok(())
}

fn lobe_case<F: Float>(exp_bits: u64, u: [u64; 2]) -> Result<(), TestCaseError> {
    // Exponent log-uniform over [1e-3, 1e6], plus 0.
    let x = unit::<f64>(exp_bits);
    let n = if x < 0.05 { 0.0 } else { 1e-3 * 1e9f64.powf(x) };
    let lobe = CosinePowerLobe::new(F::from_f64(n)).unwrap();
    let u = [unit::<F>(u[0]), unit::<F>(u[1])];
    let tol = 16.0 * (1.0 + F::MANTISSA_DIGITS as f64 * core::f64::consts::LN_2) * eps::<F>();
    contract(&lobe, Domain::Hemisphere, u, tol, true)
}

fn disk_case<F: Float>(u: [u64; 2]) -> Result<(), TestCaseError> {
    let u = [unit::<F>(u[0]), unit::<F>(u[1])];
    for (warp, polar) in [
        (&ConcentricDisk as DynDisk<'_, F>, false),
        (&PolarDisk, true),
    ] {
        let p = warp.sample(u);
        let r2 = {
            use mc_core::Vector2;
            p.x().into_f64().powi(2) + p.y().into_f64().powi(2)
        };
        prop_assert!(r2 <= 1.0 + 4.0 * eps::<F>());
        prop_assert_eq!(warp.pdf(p), F::INV_PI);
        let away = !polar
            || (u[0].into_f64() > 1e-3 && u[1].into_f64() > 1e-3 && u[1].into_f64() < 1.0 - 1e-3);
        if away {
            let v = warp.invert(p);
            let e = (v[0] - u[0]).abs().max((v[1] - u[1]).abs()).into_f64();
            prop_assert!(e <= 8.0 * eps::<F>(), "{v:?} vs {u:?}");
        }
    }
    Ok(())
}

fn frame_case<F: Float>(u: [u64; 2], v: [u64; 3]) -> Result<(), TestCaseError> {
    let (a, b) = (unit::<f64>(u[0]), unit::<f64>(u[1]));
    let (z, s, phi) = (
        1.0 - 2.0 * a,
        2.0 * (a * (1.0 - a)).sqrt(),
        core::f64::consts::TAU * b,
    );
    let n = F::Vec3::new(
        F::from_f64(s * phi.cos()),
        F::from_f64(s * phi.sin()),
        F::from_f64(z),
    );
    let frame = Frame::<F>::from_normal(n);
    let x = F::Vec3::new(
        F::from_f64(2.0 * unit::<f64>(v[0]) - 1.0),
        F::from_f64(2.0 * unit::<f64>(v[1]) - 1.0),
        F::from_f64(2.0 * unit::<f64>(v[2]) - 1.0),
    );
    let back = frame.to_local(frame.to_world(x));
    let d = to_f64::<F>(back - x);
    prop_assert!(norm(d) <= 8.0 * eps::<F>(), "{:?}", d);
    // Lengths are preserved.
    let l = (norm(to_f64::<F>(frame.to_world(x))) - norm(to_f64::<F>(x))).abs();
    prop_assert!(l <= 8.0 * eps::<F>());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn random_cones_keep_the_contract(c in any::<u64>(), t in any::<u64>(), u0 in any::<u64>(), u1 in any::<u64>()) {
        cone_case::<f32>(c, t, [u0, u1])?;
        cone_case::<f64>(c, t, [u0, u1])?;
    }

    #[test]
    fn random_lobes_keep_the_contract(n in any::<u64>(), u0 in any::<u64>(), u1 in any::<u64>()) {
        lobe_case::<f32>(n, [u0, u1])?;
        lobe_case::<f64>(n, [u0, u1])?;
    }

    #[test]
    fn disks_keep_the_contract(u0 in any::<u64>(), u1 in any::<u64>()) {
        disk_case::<f32>([u0, u1])?;
        disk_case::<f64>([u0, u1])?;
    }

    #[test]
    fn frames_round_trip(a in any::<u64>(), b in any::<u64>(), x in any::<u64>(), y in any::<u64>(), z in any::<u64>()) {
        frame_case::<f32>([a, b], [x, y, z])?;
        frame_case::<f64>([a, b], [x, y, z])?;
    }

    #[test]
    fn cosine_hemisphere_is_strictly_above_the_horizon_inside_the_square(u0 in 1u64.., u1 in 1u64..) {
        // Both uniforms > 0 (bits chosen so the top bits are nonzero).
        let u = [f32::from_canonical_u64(u0 | (1 << 40)), f32::from_canonical_u64(u1 | (1 << 40))];
        let (w, p) = CosineHemisphere.sample_with_pdf(u);
        prop_assert!(w.z() > 0.0 && p > 0.0, "{:?}", u);
    }
}
