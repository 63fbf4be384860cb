//! The f32 power law against the correctly rounded `u^(1/a)` at every `u = k·2⁻²⁴` in `[0, 1)`,
//! for exponents from the smallest accepted to the largest.
//!
//! In release (`cargo test -p mc-inversion --release --test power_law_lattice`) all 2²⁴ points
//! are checked; in debug builds every 61st, so the debug suite stays fast.

use mc_core::Float;
use mc_inversion::PowerLaw;

const STRIDE: usize = if cfg!(debug_assertions) { 61 } else { 1 };

/// The largest ulp distance of the f32 sample from the f64 reference `powf(u, 1/a)`, clamped
/// as the sampler documents (to `[lowest_sample, 1 − 2⁻²⁴]`), over the lattice.
fn worst_over_lattice(exponent: f32) -> u64 {
    let power_law = PowerLaw::<f32>::new(exponent).unwrap();
    let (lowest, highest) = (
        f64::from(power_law.lowest_sample()),
        f64::from(f32::ONE_MINUS_EPSILON),
    );
    let mut worst = 0u64;
    for k in (0u32..1 << 24).step_by(STRIDE).chain([(1 << 24) - 1]) {
        let u = f32::from_canonical_u32(k << 8);
        let x = power_law.sample(u);
        assert!(
            x.is_finite() && (0.0..1.0).contains(&x),
            "a = {exponent}: sample({u:e}) = {x:e}"
        );
        let reference =
            num_traits::Float::powf(f64::from(u), 1.0 / f64::from(exponent)).clamp(lowest, highest);
        worst = worst.max(mc_core::ulp::ulps_from_reference(x, reference));
    }
    worst
}

/// Measured: 0 ulps for every exponent below (the general form is evaluated in f64 and
/// rounded once; ½, 1 and 2 are exact forms). The test allows the 1 ulp the docs state.
#[test]
fn f32_power_law_is_within_one_ulp_on_the_whole_lattice() {
    for exponent in [
        0.1544f32,
        0.2,
        1.0 / 3.0,
        0.5,
        0.7,
        1.0,
        1.5,
        2.0,
        3.7,
        1e3,
        1e6,
        8e6,
    ] {
        let worst = worst_over_lattice(exponent);
        println!("a = {exponent}: worst {worst} ulps");
        assert!(worst <= 1, "a = {exponent}: worst error {worst} ulps");
    }
}

/// The exact forms are bit for bit `u·u` (a = ½), `√u` (a = 2) and `u` (a = 1).
#[test]
fn exact_forms_are_one_rounding() {
    let (root, square, uniform) = (
        PowerLaw::<f64>::new(0.5).unwrap(),
        PowerLaw::<f64>::new(2.0).unwrap(),
        PowerLaw::<f64>::new(1.0).unwrap(),
    );
    for k in (1u64..1 << 20).map(|k| k.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 11) {
        let u = f64::from_canonical_u64(k);
        assert_eq!(root.sample(u), (u * u).max(root.lowest_sample()));
        assert_eq!(
            square.sample(u),
            num_traits::Float::sqrt(u).max(square.lowest_sample())
        );
        assert_eq!(uniform.sample(u), u);
    }
}
