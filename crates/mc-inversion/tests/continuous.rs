//! Per-sampler tests of the analytic and tabulated 1D samplers, in f32 and f64: known answers,
//! the truncated exponential's limit at rate 0, proptest properties, and the regressions.
//!
//! The invariants every continuous sampler must keep (edge inputs, a dense grid of `u`,
//! monotonicity, pdf consistency, round trips, normalization, the cdf as the integral of the
//! pdf) run on the catalogue's one list of them: `xtask/src/catalogue/continuous_checks.rs`
//! (part of `cargo test --workspace`), with this folder's `common` checks.

mod common;

use mc_core::Float;
use mc_inversion::{
    ContinuousSampler, Exponential, Linear, PiecewiseLinear1D, PowerLaw, Tent, TruncatedExponential,
};
use proptest::prelude::*;

fn known_answers<F: Float>() {
    let close = |a: F, b: f64, tol: f64| (a.into_f64() - b).abs() <= tol;
    let tol = if F::MANTISSA_DIGITS == 24 {
        1e-6
    } else {
        1e-14
    };
    let e = Exponential::<F>::new(F::TWO).unwrap();
    assert!(close(e.sample(F::HALF), core::f64::consts::LN_2 / 2.0, tol));
    assert_eq!(e.sample(F::ZERO), F::ZERO);
    assert!(e.sample(F::ZERO).is_sign_positive());
    assert!(close(
        e.max_sample(),
        (F::MANTISSA_DIGITS as f64) * core::f64::consts::LN_2 / 2.0,
        1e-5
    ));
    assert!(close(e.pdf(F::ZERO), 2.0, 0.0));
    assert!(close(e.mean(), 0.5, 0.0));
    // Full relative precision as u → 0: x ≈ u/λ.
    let tiny = F::from_f64(1e-30);
    assert!(close(e.sample(tiny) / tiny, 0.5, tol));

    let t = TruncatedExponential::<F>::new(F::ZERO, F::from_f64(4.0)).unwrap();
    assert_eq!(t.sample(F::from_f64(0.25)), F::ONE);
    assert_eq!(t.pdf(F::ONE), F::from_f64(0.25));
    assert_eq!(t.cdf(F::TWO), F::HALF);
    let t = TruncatedExponential::<F>::new(F::ONE, F::ONE).unwrap();
    // P(x) = (1 − e^{−x})/(1 − e^{−1}); the median solves 1 − e^{−x} = (1 − e^{−1})/2.
    let median = -(1.0 - (1.0 - (-1.0f64).exp()) / 2.0).ln();
    assert!(close(t.sample(F::HALF), median, tol));
    assert!(close(t.pdf(F::ZERO), 1.0 / (1.0 - (-1.0f64).exp()), tol));

    // The exact forms: a = ½ is x = u², a = 2 is x = √u, a = 1 is x = u.
    let root = PowerLaw::<F>::new(F::HALF).unwrap();
    assert_eq!(root.sample(F::from_f64(0.375)), F::from_f64(0.140625));
    assert_eq!(root.pdf(F::from_f64(0.25)), F::ONE);
    assert_eq!(root.cdf(F::from_f64(0.140625)), F::from_f64(0.375));
    // u = 0 is kept off x = 0, where the density is +∞.
    assert_eq!(root.pdf(F::ZERO), F::infinity());
    assert_eq!(root.sample(F::ZERO), F::ZERO.next_up());
    assert!(root.pdf(root.sample(F::ZERO)).is_finite());
    let square = PowerLaw::<F>::new(F::TWO).unwrap();
    assert_eq!(square.sample(F::from_f64(0.25)), F::HALF);
    assert_eq!(square.pdf(F::ZERO), F::ZERO);
    assert!(square.sample(F::ZERO) > F::ZERO);
    assert!(close(square.mean(), 2.0 / 3.0, tol));
    let uniform = PowerLaw::<F>::new(F::ONE).unwrap();
    assert_eq!(uniform.sample(F::ZERO), F::ZERO);
    assert_eq!(uniform.sample(F::from_f64(0.3)), F::from_f64(0.3));
    assert_eq!(uniform.pdf(F::ZERO), F::ONE);
    let cube = PowerLaw::<F>::new(F::from_f64(3.0)).unwrap();
    assert!(close(cube.sample(F::from_f64(0.125)), 0.5, tol));
    assert!(close(cube.pdf(F::HALF), 0.75, tol));
    assert_eq!(cube.exponent(), F::from_f64(3.0));
    // The largest sample stays below 1 where u^(1/a) rounds to 1.
    for exponent in [0.1544, 0.2, 1.0, 2.0, 1e3, 1e6, 8e6] {
        let steep = PowerLaw::<F>::new(F::from_f64(exponent)).unwrap();
        let top = steep.sample(F::ONE_MINUS_EPSILON);
        assert!(
            top < F::ONE && steep.pdf(top) > F::ZERO,
            "a = {exponent}: {top:e}"
        );
        assert!(steep.sample(F::ZERO) >= F::ZERO);
    }
    assert_eq!(
        PowerLaw::<F>::new(F::from_f64(1e3))
            .unwrap()
            .sample(F::ONE_MINUS_EPSILON),
        F::ONE_MINUS_EPSILON
    );

    let l = Linear::<F>::new(F::ZERO, F::ONE).unwrap();
    assert!(close(l.sample(F::from_f64(0.25)), 0.5, tol));
    assert!(close(l.cdf(F::HALF), 0.25, tol));
    let l = Linear::<F>::new(F::from_f64(3.0), F::from_f64(3.0)).unwrap();
    assert_eq!(l.sample(F::from_f64(0.375)), F::from_f64(0.375));

    let tent = Tent::<F>::new(F::TWO).unwrap();
    assert_eq!(tent.sample(F::HALF), F::ZERO);
    assert!(close(tent.sample(F::from_f64(0.125)), -1.0, tol));
    assert!(close(tent.sample(F::from_f64(0.875)), 1.0, tol));
    assert_eq!(tent.pdf(F::ONE), F::from_f64(0.25));
    assert_eq!(tent.support(), (-F::TWO, F::TWO));

    // An equal-ends segment is exact: t = r.
    let flat = PiecewiseLinear1D::<F>::new(&[F::ONE, F::ONE, F::ONE], F::ZERO, F::ONE).unwrap();
    assert_eq!(flat.sample(F::from_f64(0.375)), F::from_f64(0.375));
    assert_eq!(flat.segment_count(), 2);
    // A ramp from 0: density 2x, so sample(u) = √u.
    let ramp = PiecewiseLinear1D::<F>::new(&[F::ZERO, F::ONE], F::ZERO, F::ONE).unwrap();
    assert!(close(ramp.sample(F::from_f64(0.25)), 0.5, tol));
    assert!(ramp.sample(F::ZERO) > F::ZERO, "kept off the zero node");
    assert_eq!(ramp.integral(), 0.5);
}

#[test]
fn known_answers_f32() {
    known_answers::<f32>();
}

#[test]
fn known_answers_f64() {
    known_answers::<f64>();
}

/// The truncated exponential tends to the uniform smoothly: no jump at the series threshold
/// and none at rate 0.
fn truncated_exponential_is_smooth_at_zero_rate<F: Float>() {
    let max = F::from_f64(3.0);
    let rates = [0.0, 1e-300, 1e-20, 9.99e-10, 1e-9, 1.01e-9, 1e-6];
    for &u in &[0.0, 0.1, 0.5, 0.9, F::ONE_MINUS_EPSILON.into_f64()] {
        let u = F::from_f64(u);
        let uniform = TruncatedExponential::<F>::new(F::ZERO, max).unwrap();
        for &rate in &rates {
            let s = TruncatedExponential::<F>::new(F::from_f64(rate), max).unwrap();
            let (x, x0) = (s.sample(u).into_f64(), uniform.sample(u).into_f64());
            // Exactly: x ≈ x0·(1 − k(1 − u)/2), k = 3·rate.
            let expected = x0 * (1.0 - 1.5 * rate * (1.0 - u.into_f64()));
            let k = 3.0 * rate;
            let tol = 4.0 * F::epsilon().into_f64() * 3.0 + 3.0 * k * k;
            assert!(
                (x - expected).abs() <= tol,
                "rate {rate}, u {u:e}: {x} vs {expected}"
            );
            let p = s.pdf(F::ONE).into_f64();
            assert!(
                (p - (1.0 + 1.5 * rate - rate) / 3.0).abs() <= tol,
                "rate {rate}: pdf {p}"
            );
        }
    }
}

#[test]
fn truncated_exponential_is_smooth_at_zero_rate_f32() {
    truncated_exponential_is_smooth_at_zero_rate::<f32>();
}

#[test]
fn truncated_exponential_is_smooth_at_zero_rate_f64() {
    truncated_exponential_is_smooth_at_zero_rate::<f64>();
}

fn uniform<F: Float>() -> impl Strategy<Value = F> {
    any::<u64>().prop_map(F::from_canonical_u64)
}

fn check_pair<F: Float>(
    s: &dyn ContinuousSampler<F>,
    u1: F,
    u2: F,
    roundtrip_eps: f64,
) -> Result<(), TestCaseError> {
    let (lo, hi) = if u1 <= u2 { (u1, u2) } else { (u2, u1) };
    let (a, b) = (s.sample(lo), s.sample(hi));
    let (support_lo, support_hi) = s.support();
    prop_assert!(a.is_finite() && b.is_finite());
    prop_assert!(support_lo <= a && b <= support_hi);
    prop_assert!(
        a <= b,
        "not monotone: sample({lo:e}) = {a:e} > sample({hi:e}) = {b:e}"
    );
    let pdf = s.pdf(a);
    prop_assert!(pdf > F::ZERO);
    prop_assert_eq!(s.sample_with_pdf(lo), (a, pdf));
    let (err, _) = common::roundtrip_error(s, lo);
    prop_assert!(err <= roundtrip_eps, "round trip {err} ε at u = {lo:e}");
    Ok(())
}

proptest! {
    #[test]
    fn exponential_properties(rate in 1e-6f64..1e6, u1 in uniform::<f64>(), u2 in uniform::<f64>()) {
        check_pair(&Exponential::<f64>::new(rate).unwrap(), u1, u2, 2.0)?;
        check_pair(&Exponential::<f32>::new(rate as f32).unwrap(), u1 as f32, u2 as f32, 2.0)?;
    }

    #[test]
    fn power_law_properties(exponent in prop_oneof![0.1544f64..1.0, 1.0f64..10.0, 10.0f64..8e6], u1 in uniform::<f64>(), u2 in uniform::<f64>()) {
        check_pair(&PowerLaw::<f64>::new(exponent).unwrap(), u1, u2, 2.0)?;
        check_pair(&PowerLaw::<f32>::new(exponent as f32).unwrap(), u1 as f32, u2 as f32, 2.0)?;
    }

    #[test]
    fn truncated_exponential_properties(rate in prop_oneof![Just(0.0), 1e-15f64..1e-6, 1e-6f64..1e3], max in 1e-3f64..1e3, u1 in uniform::<f64>(), u2 in uniform::<f64>()) {
        check_pair(&TruncatedExponential::<f64>::new(rate, max).unwrap(), u1, u2, 2.0)?;
        check_pair(&TruncatedExponential::<f32>::new(rate as f32, max as f32).unwrap(), u1 as f32, u2 as f32, 2.0)?;
    }

    #[test]
    fn linear_and_tent_properties(a in 0.0f64..10.0, b in 0.0f64..10.0, radius in 1e-3f64..1e3, u1 in uniform::<f32>(), u2 in uniform::<f32>()) {
        prop_assume!(a + b > 0.0);
        check_pair(&Linear::<f32>::new(a as f32, b as f32).unwrap(), u1, u2, 2.0)?;
        check_pair(&Tent::<f32>::new(radius as f32).unwrap(), u1, u2, 2.0)?;
        check_pair(&Tent::<f64>::new(radius).unwrap(), u1 as f64, u2 as f64, 2.0)?;
        check_pair(&Linear::<f64>::new(a, b).unwrap(), u1 as f64, u2 as f64, 2.0)?;
    }

    #[test]
    fn piecewise_properties(values in proptest::collection::vec(prop_oneof![Just(0.0f64), 0.0f64..100.0], 2..40), min in -100.0f64..100.0, width in 1e-2f64..1e2, u1 in uniform::<f64>(), u2 in uniform::<f64>()) {
        prop_assume!(values.iter().any(|&v| v > 0.0));
        let max = min + width;
        let constant = mc_inversion::PiecewiseConstant1D::<f64>::new(&values, min, max).unwrap();
        check_pair(&constant, u1, u2, 4.0)?;
        let linear = PiecewiseLinear1D::<f64>::new(&values, min, max).unwrap();
        check_pair(&linear, u1, u2, 4.0)?;
        let values32: Vec<f32> = values.iter().map(|&v| v as f32).collect();
        let constant = mc_inversion::PiecewiseConstant1D::<f32>::new(&values32, min as f32, max as f32).unwrap();
        check_pair(&constant, u1 as f32, u2 as f32, 4.0)?;
        let linear = PiecewiseLinear1D::<f32>::new(&values32, min as f32, max as f32).unwrap();
        check_pair(&linear, u1 as f32, u2 as f32, 4.0)?;
    }
}

/// Adjacent f64 inputs never step back on increasing linear densities, where a plain
/// `r(a + b)/(a + √((1 − r)a² + r·b²))` does (measured: up to 4 ulps in 3% of pairs).
#[test]
fn increasing_linear_densities_are_monotone_between_adjacent_f64_inputs() {
    let linear = [
        Linear::<f64>::new(0.3, 5.0).unwrap(),
        Linear::<f64>::new(0.0, 1.0).unwrap(),
    ];
    let piecewise = PiecewiseLinear1D::<f64>::new(&[0.0, 0.0, 1.0, 3.0, 0.0], 0.0, 4.0).unwrap();
    let samplers: [&dyn ContinuousSampler<f64>; 3] = [&linear[0], &linear[1], &piecewise];
    for sampler in samplers {
        for k in 0..1u32 << 12 {
            let mut u = k as f64 / 4096.0;
            let mut previous = sampler.sample(u);
            for _ in 0..64 {
                u = u.next_up();
                let x = sampler.sample(u);
                assert!(
                    previous <= x,
                    "steps back at u = {u:e}: {previous:e} > {x:e}"
                );
                previous = x;
            }
        }
        // And at the tiniest inputs, across the 2⁻⁵⁰⁰ switch of scaling.
        let mut u = f64::from_bits(1);
        let mut previous = sampler.sample(u);
        for _ in 0..2000 {
            u *= 1.9;
            if u >= 1.0 {
                break; // the uniform's range ends here (u ≥ 1 is outside [0, 1))
            }
            let x = sampler.sample(u);
            assert!(previous <= x && x.is_finite(), "u = {u:e}");
            previous = x;
        }
        let boundary = 2f64.powi(-500);
        let mut u = boundary.next_down().next_down().next_down();
        let mut previous = sampler.sample(u);
        for _ in 0..6 {
            u = u.next_up();
            let x = sampler.sample(u);
            assert!(previous <= x, "steps back at u = {u:e} near 2⁻⁵⁰⁰");
            previous = x;
        }
    }
}

/// Found by `piecewise_properties`: on `[−67.4, −1.19]`, samples near −5 were measured from
/// `min` and came out 8 ulps (f64) from the table's exact inverse; now every bin edge is
/// measured from the nearer end of the domain, and the round trip is exact here.
#[test]
fn tables_far_from_zero_invert_to_the_last_ulp() {
    let mut values = [0.0f64; 17];
    values[15] = 86.4820856851676;
    let (min, width) = (-67.40120399413692, 66.21527499024768);
    let u = 5.821213368766616e-1;
    let constant =
        mc_inversion::PiecewiseConstant1D::<f64>::new(&values, min, min + width).unwrap();
    let linear = PiecewiseLinear1D::<f64>::new(&values, min, min + width).unwrap();
    let samplers: [&dyn ContinuousSampler<f64>; 2] = [&constant, &linear];
    for s in samplers {
        let (err, ulps) = common::roundtrip_error(s, u);
        assert!(ulps <= 1 && err <= 1.0, "round trip {err} ε, {ulps} ulps");
        // The ends of the domain stay exact.
        assert_eq!((s.cdf(min), s.cdf(min + width)), (0.0, 1.0));
    }
}

/// A uniform outside [0, 1) (u = 1, as pbrt-v4's and Mitsuba 3's tests feed on purpose, u < 0,
/// NaN) still reaches an outcome of positive probability: [0, 1, 0] at u = 1 used to return
/// x = 2 with pdf 0, and x = 0 with pdf 0 at u = −1.
///
/// Release builds only: debug builds assert that every `sample` gets a uniform in [0, 1)
/// (`mc_core::debug_assert_canonical!`, tested in each crate's `canonical` tests), and that
/// assertion fires first. CI runs it in `cargo test --release`.
#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "feeds u outside [0, 1) on purpose, which debug builds assert against; run with --release"
)]
fn tables_clamp_uniforms_outside_the_unit_interval() {
    fn check<F: Float>() {
        let values = [F::ZERO, F::ONE, F::ZERO];
        let constant =
            mc_inversion::PiecewiseConstant1D::<F>::new(&values, F::ZERO, F::from_f64(3.0))
                .unwrap();
        let linear = PiecewiseLinear1D::<F>::new(
            &[F::ZERO, F::ZERO, F::ONE, F::ZERO, F::ZERO],
            F::ZERO,
            F::from_f64(4.0),
        )
        .unwrap();
        let samplers: [&dyn ContinuousSampler<F>; 2] = [&constant, &linear];
        for s in samplers {
            for u in [
                F::ONE,
                F::TWO,
                -F::ONE,
                F::nan(),
                F::infinity(),
                F::neg_infinity(),
            ] {
                let x = s.sample(u);
                assert!(
                    s.pdf(x) > F::ZERO,
                    "[{}] sample({u:?}) = {x:?} has pdf 0",
                    F::NAME
                );
            }
        }
        let table = mc_inversion::PiecewiseConstant2D::<F>::new(
            &[F::ZERO, F::ONE, F::ZERO, F::ZERO, F::ONE, F::ZERO],
            3,
            2,
            [F::ZERO; 2],
            [F::ONE; 2],
        )
        .unwrap();
        for u in [[F::ONE, F::ONE], [-F::ONE, F::TWO], [F::nan(), F::nan()]] {
            let p = table.sample(u);
            assert!(
                table.pdf(p) > F::ZERO,
                "[{}] 2D sample({u:?}) has pdf 0",
                F::NAME
            );
        }
    }
    check::<f32>();
    check::<f64>();
}
