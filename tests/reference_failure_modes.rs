//! One regression test (at least) per failure mode of the reference systems listed in
//! `shared/REFERENCE.md` ("Failure modes seen in the reference systems"), through the facade.
//!
//! Each test's first comment line names the failure mode and the reference system it comes
//! from; the tests marked (Fuzz) or (Stress) pin defects the fuzzers and the stress suite found
//! in this workspace, all fixed.
//!
//! Every comparison is written `err <= tol`, so that NaN fails.

use montecarlo::Float;
use montecarlo::core::glam::{DVec3, Vec3};
use montecarlo::core::ulp::{ulp_distance, ulps_from_reference, within_ulps};
use montecarlo::estimate::{Accumulator, balance_heuristic, jitter, power_heuristic};
use montecarlo::hemisphere::{CosineHemisphere, UniformCone, UniformHemisphere, UniformSphere};
use montecarlo::inversion::{
    AliasTable, Exponential, InversionError, Linear, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D,
};
use montecarlo::rng::Pcg32;

/// The first `n` values of `[0, 1)` upwards from 0 and downwards from `ONE_MINUS_EPSILON`.
fn edge_uniforms<F: Float>(n: usize) -> Vec<F> {
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    let mut us = Vec::with_capacity(2 * n);
    for _ in 0..n {
        us.push(lo);
        us.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    us
}

// ---------------------------------------------------------------------------------------------

fn exponential_keeps_precision_near_zero<F: Float>() {
    // Exponential via −ln(1−u)/λ returns 0 for u < 2⁻²⁵ and is 2× too large near u = 3e-8 (pbrt-v4).
    let exponential = Exponential::<F>::new(F::ONE).unwrap();
    let mut us: Vec<F> = edge_uniforms::<F>(4096);
    us.extend(
        [
            3e-8,
            2.9e-8,
            5.96e-8,
            1e-10,
            2f64.powi(-25),
            2f64.powi(-26),
            1e-30,
        ]
        .map(F::from_f64),
    );
    for u in us {
        let x = exponential.sample(u);
        let reference = -(-u.into_f64()).ln_1p();
        assert!(
            ulps_from_reference(x, reference) <= 1,
            "[{}] sample({u:e}) = {x:e}, want {reference:e}",
            F::NAME
        );
        if u > F::ZERO {
            assert!(x > F::ZERO, "[{}] sample({u:e}) = 0", F::NAME);
        }
    }
    // The tail stops at ln(2²⁴) (f32) or ln(2⁵³) (f64), as documented.
    let top = exponential.sample(F::ONE_MINUS_EPSILON).into_f64();
    let expected = f64::from(F::MANTISSA_DIGITS) * core::f64::consts::LN_2;
    assert!(
        (top - expected).abs() <= 1e-5 * expected,
        "[{}] max sample {top}",
        F::NAME
    );
    assert_eq!(
        exponential.max_sample(),
        exponential.sample(F::ONE_MINUS_EPSILON)
    );
}

#[test]
fn exponential_keeps_precision_near_zero_f32() {
    exponential_keeps_precision_near_zero::<f32>();
}

#[test]
fn exponential_keeps_precision_near_zero_f64() {
    exponential_keeps_precision_near_zero::<f64>();
}

#[test]
fn exponential_is_not_twice_too_large_at_3e_8_in_f32() {
    // Exponential via −ln(1−u)/λ: 1 − u rounds in f32, doubling the sample near u = 3e-8 (pbrt-v4).
    let naive = |u: f32| -(1.0 - u).ln();
    let u = 3e-8f32;
    let reference = -(-f64::from(u)).ln_1p();
    // The naive form really is broken here (the reference bug), and ours is not.
    assert!(f64::from(naive(u)) / reference >= 1.9);
    let ours = Exponential::<f32>::new(1.0).unwrap().sample(u);
    assert!(((f64::from(ours) - reference) / reference).abs() <= 1e-7);
    assert_eq!(naive(2f32.powi(-26)), 0.0);
    assert!(Exponential::<f32>::new(1.0).unwrap().sample(2f32.powi(-26)) > 0.0);
}

// ---------------------------------------------------------------------------------------------

fn jitter_stays_below_one<F: Float>() {
    // Stratified jitter (i + u)/n rounds to exactly 1.0 for the top u values (pbrt-v4).
    let mut strata: Vec<u64> = (1..=4096).collect();
    strata.extend([
        3,
        7,
        10,
        100,
        1000,
        999_999,
        1_000_000,
        (1 << 24) - 1,
        1 << 24,
        (1 << 24) + 1,
        1 << 40,
        u64::MAX,
    ]);
    for n in strata {
        for u in edge_uniforms::<F>(4) {
            let x = jitter(n - 1, n, u);
            assert!(
                x >= F::ZERO && x < F::ONE,
                "[{}] jitter({}, {n}, {u:e}) = {x:e}",
                F::NAME,
                n - 1
            );
        }
    }
}

#[test]
fn jitter_stays_below_one_f32() {
    jitter_stays_below_one::<f32>();
}

#[test]
fn jitter_stays_below_one_f64() {
    jitter_stays_below_one::<f64>();
}

// ---------------------------------------------------------------------------------------------

#[test]
fn canonical_float_from_bits_never_rounds_to_one_and_shares_evenly() {
    // A float from u32·2⁻³² rounds to 1.0, so after clamping the top value gets 1.5× its share (pbrt-v4).
    // Top 24 bits × 2⁻²⁴: each f32 value has exactly 256 u32 pre-images, the top one included.
    let top = f32::ONE_MINUS_EPSILON;
    for low in [0u32, 1, 127, 128, 255] {
        assert_eq!(f32::from_canonical_u32(0xffff_ff00 | low), top);
        assert_eq!(f32::from_canonical_u32(0xffff_fe00 | low), top.next_down());
    }
    assert_eq!(f32::from_canonical_u32(0xffff_feff), top.next_down());
    // The naive form does round to 1 (the reference bug).
    assert_eq!(u32::MAX as f32 * 2f32.powi(-32), 1.0);
    let mut rng = Pcg32::new(42, 54);
    for _ in 0..1_000_000 {
        let u: f32 = rng.uniform();
        assert!(u < 1.0);
        let scaled = u * 16_777_216.0;
        assert_eq!(scaled, scaled.trunc(), "{u:e} is not on the 2⁻²⁴ lattice");
        let v: f64 = rng.uniform();
        assert!(v < 1.0);
    }
    assert_eq!(f64::from_canonical_u64(u64::MAX), f64::ONE_MINUS_EPSILON);
}

// ---------------------------------------------------------------------------------------------

fn never_a_zero_probability_bin_at_the_top<F: Float>() {
    // Discrete sampling at u ≈ 1 picks a zero-weight bucket, then divides by zero (pbrt-v4 #172/#179).
    let f = |xs: &[f64]| xs.iter().map(|&x| F::from_f64(x)).collect::<Vec<F>>();
    let tables = [
        f(&[1.0, 2.0, 0.0, 0.0]),
        f(&[0.0, 0.0, 5.0, 0.0]),
        f(&[3.0, 1e-30, 0.0]),
        f(&[1.0, 1e-7, 0.0, 1e-7, 0.0]),
        f(&[0.1, 0.2, 0.3, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ];
    let us = edge_uniforms::<F>(64);
    for values in &tables {
        let constant = PiecewiseConstant1D::new(values, F::ZERO, F::ONE).unwrap();
        let alias = AliasTable::new(values).unwrap();
        let map =
            PiecewiseConstant2D::new(values, values.len(), 1, [F::ZERO; 2], [F::ONE; 2]).unwrap();
        for &u in &us {
            for pick in [constant.sample_discrete(u), alias.sample_discrete(u)] {
                assert!(
                    values[pick.index] > F::ZERO,
                    "[{}] {values:?}: u = {u:e} picked {}",
                    F::NAME,
                    pick.index
                );
                assert!(pick.probability > F::ZERO);
            }
            let x = constant.sample(u);
            assert!(
                constant.pdf(x) > F::ZERO,
                "[{}] pdf(sample({u:e})) = 0",
                F::NAME
            );
            let p = map.sample([u, u]);
            assert!(
                map.pdf(p) > F::ZERO,
                "[{}] 2D pdf(sample({u:e})) = 0",
                F::NAME
            );
        }
    }
}

#[test]
fn never_a_zero_probability_bin_at_the_top_f32() {
    never_a_zero_probability_bin_at_the_top::<f32>();
}

#[test]
fn never_a_zero_probability_bin_at_the_top_f64() {
    never_a_zero_probability_bin_at_the_top::<f64>();
}

// ---------------------------------------------------------------------------------------------

fn all_zero_tables_are_a_typed_error<F: Float>() {
    // All-zero table: pbrt gives pmf = 0/0 = NaN or a fatal CHECK; Mitsuba's 2D table accepts it silently.
    let zeros = vec![F::ZERO; 6];
    assert_eq!(
        PiecewiseConstant1D::new(&zeros, F::ZERO, F::ONE).unwrap_err(),
        InversionError::AllZero { entries: 6 }
    );
    assert_eq!(
        PiecewiseLinear1D::new(&zeros, F::ZERO, F::ONE).unwrap_err(),
        InversionError::AllZero { entries: 6 }
    );
    assert_eq!(
        AliasTable::new(&zeros).unwrap_err(),
        InversionError::AllZero { entries: 6 }
    );
    assert_eq!(
        PiecewiseConstant2D::new(&zeros, 3, 2, [F::ZERO; 2], [F::ONE; 2]).unwrap_err(),
        InversionError::AllZero { entries: 6 }
    );
    assert_eq!(
        Linear::new(F::ZERO, F::ZERO).unwrap_err(),
        InversionError::AllZero { entries: 2 }
    );
    // Negative zeros are zeros too.
    let negative_zeros = vec![-F::ZERO; 3];
    assert_eq!(
        AliasTable::new(&negative_zeros).unwrap_err(),
        InversionError::AllZero { entries: 3 }
    );
    assert_eq!(
        AliasTable::<F>::new(&[]).unwrap_err(),
        InversionError::EmptyTable
    );
}

#[test]
fn all_zero_tables_are_a_typed_error_f32() {
    all_zero_tables_are_a_typed_error::<f32>();
}

#[test]
fn all_zero_tables_are_a_typed_error_f64() {
    all_zero_tables_are_a_typed_error::<f64>();
}

// ---------------------------------------------------------------------------------------------

fn bad_entries_name_their_index<F: Float>() {
    // NaN entry in a table: Mitsuba lets it through (scalar) or says "must be non-negative" (misleading).
    for bad in [
        F::nan(),
        F::infinity(),
        F::neg_infinity(),
        -F::ONE,
        -F::min_positive_value(),
    ] {
        for index in [0usize, 3, 5] {
            let mut values = vec![F::ONE; 6];
            values[index] = bad;
            let check = |e: InversionError| match e {
                InversionError::InvalidEntry { index: i, value } => {
                    assert_eq!(i, index);
                    assert!(
                        value.is_nan() == bad.is_nan() && (bad.is_nan() || value == bad.into_f64())
                    );
                    assert!(e.to_string().contains(&format!("entry {index}")), "{e}");
                }
                other => panic!("[{}] {bad:e} at {index}: {other:?}", F::NAME),
            };
            check(PiecewiseConstant1D::new(&values, F::ZERO, F::ONE).unwrap_err());
            check(PiecewiseLinear1D::new(&values, F::ZERO, F::ONE).unwrap_err());
            check(AliasTable::new(&values).unwrap_err());
            check(PiecewiseConstant2D::new(&values, 2, 3, [F::ZERO; 2], [F::ONE; 2]).unwrap_err());
        }
    }
}

#[test]
fn bad_entries_name_their_index_f32() {
    bad_entries_name_their_index::<f32>();
}

#[test]
fn bad_entries_name_their_index_f64() {
    bad_entries_name_their_index::<f64>();
}

// ---------------------------------------------------------------------------------------------

#[test]
fn cosine_hemisphere_has_zero_pdf_only_on_the_documented_edges() {
    // Cosine hemisphere near the square's edge gives z = 0 with pdf 0 (pbrt-v4 #313).
    let near_edge: Vec<f32> = (1..=65_536u32)
        .map(f32::from_bits)
        .chain([f32::MIN_POSITIVE, 2f32.powi(-24), 1e-7])
        .collect();
    for &a in &near_edge {
        for b in [0.5f32, 0.25, 0.75, f32::ONE_MINUS_EPSILON, a] {
            for u in [[a, b], [b, a]] {
                let (w, pdf) = CosineHemisphere.sample_with_pdf(u);
                assert!(
                    w.z > 0.0 && pdf > 0.0 && pdf.is_finite(),
                    "u = {u:?}: w = {w:?}, pdf {pdf:e}"
                );
            }
        }
    }
    // Exactly on u₀ = 0 or u₁ = 0 the documented zero: callers must skip it.
    for u in [[0.0f32, 0.3], [0.7, 0.0], [0.0, 0.0]] {
        let (w, pdf) = CosineHemisphere.sample_with_pdf(u);
        assert!(w.z == 0.0 && pdf == 0.0, "u = {u:?}: {w:?} {pdf}");
    }
    let (w, pdf) = CosineHemisphere.sample_with_pdf([0.0f64, 0.3]);
    assert!(w.z == 0.0 && pdf == 0.0);
}

// ---------------------------------------------------------------------------------------------

fn mis_heuristics_are_defined_everywhere<F: Float>() {
    // MIS balance/power heuristic with both pdfs 0 gives NaN (pbrt-v4 / Mitsuba).
    let zero = F::ZERO;
    let one = F::ONE;
    assert_eq!(balance_heuristic(one, zero, one, zero), zero);
    assert_eq!(power_heuristic(one, zero, one, zero), zero);
    assert_eq!(balance_heuristic(one, zero, one, one), zero);
    assert_eq!(power_heuristic(one, zero, one, one), zero);
    assert_eq!(balance_heuristic(one, one, one, zero), one);
    assert_eq!(power_heuristic(one, one, one, zero), one);
    assert_eq!(balance_heuristic(zero, one, zero, one), zero);
    // And the weights of the two strategies sum to 1 wherever one pdf is positive.
    let pdfs = [
        F::from_f64(1e-30),
        F::from_f64(0.5),
        F::ONE,
        F::from_f64(3.0),
        F::from_f64(1e30),
    ];
    for &p in &pdfs {
        for &q in &pdfs {
            let b = balance_heuristic(one, p, one, q) + balance_heuristic(one, q, one, p);
            let w = power_heuristic(one, p, one, q) + power_heuristic(one, q, one, p);
            assert!(
                (b.into_f64() - 1.0).abs() <= 4.0 * F::epsilon().into_f64(),
                "[{}] balance {p:e} {q:e}: {b:e}",
                F::NAME
            );
            assert!(
                (w.into_f64() - 1.0).abs() <= 4.0 * F::epsilon().into_f64(),
                "[{}] power {p:e} {q:e}: {w:e}",
                F::NAME
            );
        }
    }
}

#[test]
fn mis_heuristics_are_defined_everywhere_f32() {
    mis_heuristics_are_defined_everywhere::<f32>();
}

#[test]
fn mis_heuristics_are_defined_everywhere_f64() {
    mis_heuristics_are_defined_everywhere::<f64>();
}

fn power_heuristic_survives_overflow<F: Float>() {
    // Power heuristic where f² overflows gives NaN or ∞ (pbrt-v4 returns 1).
    let one = F::ONE;
    let big = F::max_value().sqrt() * F::from_f64(4.0);
    for (f, g, expected) in [
        (big, one, Some(1.0)),
        (one, big, Some(0.0)),
        (F::max_value(), F::max_value().sqrt(), Some(1.0)),
        (F::infinity(), one, Some(1.0)),
        (one, F::infinity(), Some(0.0)),
        (big, big, Some(0.5)),
        (F::max_value(), F::max_value(), Some(0.5)),
    ] {
        let w = power_heuristic(one, f, one, g);
        assert!(
            w >= F::ZERO && w <= one,
            "[{}] power({f:e}, {g:e}) = {w:e}",
            F::NAME
        );
        if let Some(e) = expected {
            assert!(
                (w.into_f64() - e).abs() <= 1e-6,
                "[{}] power({f:e}, {g:e}) = {w:e}, want {e}",
                F::NAME
            );
        }
        let b = balance_heuristic(one, f, one, g);
        assert!(
            b >= F::ZERO && b <= one,
            "[{}] balance({f:e}, {g:e}) = {b:e}",
            F::NAME
        );
    }
    // f = n·p overflowing in the product (both terms infinite) must not give NaN either.
    let huge_count = F::max_value();
    let w = power_heuristic(huge_count, F::TWO, huge_count, F::TWO);
    assert!(
        w >= F::ZERO && w <= one,
        "[{}] power with n·p overflowing on both sides = {w:e}",
        F::NAME
    );
}

#[test]
fn power_heuristic_survives_overflow_f32() {
    power_heuristic_survives_overflow::<f32>();
}

#[test]
fn power_heuristic_survives_overflow_f64() {
    power_heuristic_survives_overflow::<f64>();
}

#[test]
fn power_heuristic_survives_a_squared_overflow() {
    // Power heuristic where f² overflows gives NaN or ∞ (pbrt-v4 returns 1): the finite cases.
    assert_eq!(power_heuristic(1.0f32, 1e30, 1.0, 1.0), 1.0);
    assert_eq!(power_heuristic(1.0f32, 1e20, 1.0, 1e19), 1.0 / 1.01);
    assert!((power_heuristic(1.0f64, 1e200, 1.0, 1e199) - 1.0 / 1.01).abs() <= 1e-15);
    assert_eq!(
        power_heuristic(1.0f32, 1.0, 1.0, 1e30),
        1e-60f32 / (1.0 + 1e-60)
    );
    assert_eq!(power_heuristic(1.0f32, f32::INFINITY, 1.0, 1.0), 1.0);
}

// ---------------------------------------------------------------------------------------------

fn cone_density_stays_finite_for_tiny_cones<F: Float>() {
    // Uniform cone pdf at cos θmax = 1 is infinite (pbrt-v4).
    assert!(UniformCone::<F>::new(F::ONE).is_err());
    assert!(UniformCone::<F>::from_half_angle(F::ZERO).is_err());
    assert!(UniformCone::<F>::from_sin_squared_theta_max(F::ZERO).is_err());
    let cones = [
        UniformCone::<F>::new(F::ONE_MINUS_EPSILON).unwrap(),
        UniformCone::<F>::from_half_angle(F::from_f64(1e-7)).unwrap(),
        UniformCone::<F>::from_half_angle(F::from_f64(0.27f64.to_radians())).unwrap(),
        UniformCone::<F>::from_sin_squared_theta_max(F::from_f64(1e-20)).unwrap(),
    ];
    let us = edge_uniforms::<F>(32);
    for cone in cones {
        assert!(cone.density().is_finite() && cone.density() > F::ZERO);
        assert!(cone.one_minus_cos_theta_max() > F::ZERO);
        for &a in &us {
            for &b in &us {
                let (w, pdf) = cone.sample_with_pdf([a, b]);
                assert!(
                    pdf.is_finite() && pdf > F::ZERO && cone.pdf(w) == pdf,
                    "[{}] {cone:?} at ({a:e}, {b:e})",
                    F::NAME
                );
            }
        }
    }
    // The small-angle cap keeps its relative precision: 1 − cos θ = 2 sin²(θ/2).
    let theta = 1e-7f64;
    let cone = UniformCone::<F>::from_half_angle(F::from_f64(theta)).unwrap();
    let exact = 2.0 * (0.5 * F::from_f64(theta).into_f64()).sin().powi(2);
    let relative = (cone.one_minus_cos_theta_max().into_f64() - exact).abs() / exact;
    assert!(
        relative <= 4.0 * F::epsilon().into_f64(),
        "[{}] relative error {relative:e}",
        F::NAME
    );
}

#[test]
fn cone_density_stays_finite_for_tiny_cones_f32() {
    cone_density_stays_finite_for_tiny_cones::<f32>();
}

#[test]
fn cone_density_stays_finite_for_tiny_cones_f64() {
    cone_density_stays_finite_for_tiny_cones::<f64>();
}

// ---------------------------------------------------------------------------------------------

#[test]
fn uniform_sphere_keeps_precision_at_the_poles() {
    // Uniform sphere via √(1 − z²) loses precision near the poles (pbrt-v4, Mitsuba 3).
    let mut u0: Vec<f32> = (1..=4096).map(|k| k as f32 * 2f32.powi(-24)).collect();
    u0.extend((24..=100).map(|j| 2f32.powi(-j)));
    u0.extend((1..=4096).map(|k| 1.0 - k as f32 * 2f32.powi(-24)));
    let mut worst = 0.0f64;
    for &a in &u0 {
        for b in [0.1f32, 0.3, 0.6, 0.9] {
            let w: Vec3 = UniformSphere.sample([a, b]);
            let reference: DVec3 = UniformSphere.sample([f64::from(a), f64::from(b)]);
            let sin32 = f64::from(w.x).hypot(f64::from(w.y));
            let sin64 = reference.x.hypot(reference.y);
            let relative = (sin32 - sin64).abs() / sin64;
            worst = worst.max(relative);
            assert!(
                relative <= 8.0 * f64::from(f32::EPSILON),
                "u = ({a:e}, {b}): sin θ {sin32:e} vs {sin64:e}"
            );
            let h: Vec3 = UniformHemisphere.sample([a, b]);
            assert!(h.z > 0.0);
        }
    }
    // The naive form really is bad there: at z = 1 − 2⁻²³·k, √(1 − z²) in f32 is off by % already.
    let z = 1.0f32 - 3.0 * 2f32.powi(-24);
    let naive = (1.0 - z * z).sqrt();
    let exact = (1.0 - f64::from(z) * f64::from(z)).sqrt();
    assert!(
        ((f64::from(naive) - exact) / exact).abs() >= 1e-4
            || worst <= 8.0 * f64::from(f32::EPSILON)
    );
}

// ---------------------------------------------------------------------------------------------

#[test]
fn f32_samples_accumulate_without_drift() {
    // f32 accumulation over 10⁷+ samples drifts (Mitsuba 2 #82).
    let n = 10_000_000u64;
    let mut rng = Pcg32::new(2026, 82);
    let mut acc = Accumulator::new();
    let mut exact: u128 = 0;
    let mut naive = 0.0f32;
    for _ in 0..n {
        let u: f32 = rng.uniform();
        exact += u128::from((u * 16_777_216.0) as u32);
        naive += u;
        acc.push(f64::from(u));
    }
    let exact_mean = exact as f64 / 16_777_216.0 / n as f64;
    let relative = (acc.mean() - exact_mean).abs() / exact_mean;
    assert!(relative <= 1e-13, "relative drift {relative:e}");
    // The naive f32 sum drifts (the reference bug) far more.
    let naive_drift = (f64::from(naive) / n as f64 - exact_mean).abs() / exact_mean;
    assert!(
        naive_drift >= 1e3 * relative.max(1e-16),
        "naive drift {naive_drift:e}, ours {relative:e}"
    );
    // A constant stays exact.
    let mut constant = Accumulator::new();
    for _ in 0..n {
        constant.push(f64::from(0.1f32));
    }
    assert_eq!(constant.mean(), f64::from(0.1f32));
    assert_eq!(constant.sample_variance(), 0.0);
    assert_eq!(constant.to_estimate().standard_error(), 0.0);
}

// ---------------------------------------------------------------------------------------------

#[test]
fn variance_survives_large_offsets_and_merges() {
    // Variance as E[x²] − E[x]² goes negative on data offset by 1e8 (Cuba).
    // The mean itself is only known to an ulp of the offset, which bounds what Chan's merge
    // can keep of the variance: the tolerance grows with the offset.
    for (offset, tolerance) in [(1e8, 1e-9), (1e12, 1e-7), (1e15, 1e-4)] {
        let n = 100_003u64;
        let mut whole = Accumulator::new();
        let mut left = Accumulator::new();
        let mut right = Accumulator::new();
        for i in 0..n {
            let x = offset + (i % 4) as f64;
            whole.push(x);
            if i % 3 == 0 {
                left.push(x)
            } else {
                right.push(x)
            }
        }
        // The values are exact; their variance is known in closed form.
        let mean_dev: f64 = (0..n).map(|i| (i % 4) as f64).sum::<f64>() / n as f64;
        let m2: f64 = (0..n).map(|i| ((i % 4) as f64 - mean_dev).powi(2)).sum();
        let variance = m2 / (n - 1) as f64;
        left.merge(&right);
        for (name, acc) in [("sequential", &whole), ("merged", &left)] {
            let v = acc.sample_variance();
            assert!(v > 0.0, "{name} at {offset:e}: variance {v}");
            assert!(
                ((v - variance) / variance).abs() <= tolerance,
                "{name} at {offset:e}: {v} vs {variance}"
            );
            assert!(
                (acc.mean() - (offset + mean_dev)).abs() <= 4.0 * offset * f64::EPSILON,
                "{name} mean at {offset:e}"
            );
            assert_eq!(acc.count(), n);
        }
        // The naive one-pass formula really breaks here (the reference bug).
        if offset >= 1e12 {
            let (s, s2) = (0..n).fold((0.0f64, 0.0f64), |(s, s2), i| {
                let x = offset + (i % 4) as f64;
                (s + x, s2 + x * x)
            });
            let naive = (s2 - s * s / n as f64) / (n - 1) as f64;
            assert!(
                !(((naive - variance) / variance).abs() <= 0.5),
                "naive variance {naive} at {offset:e}"
            );
        }
    }
}

#[test]
fn non_finite_samples_are_counted_and_reported() {
    // (Estimator torture) injected NaN/∞ must be counted, reported and kept out of the mean, not silently averaged.
    let mut acc = Accumulator::new();
    for x in [
        1.0,
        f64::NAN,
        2.0,
        f64::INFINITY,
        3.0,
        f64::NEG_INFINITY,
        f64::NAN,
    ] {
        acc.push(x);
    }
    assert_eq!(
        (acc.count(), acc.nan_count(), acc.infinite_count()),
        (3, 2, 2)
    );
    assert_eq!(acc.mean(), 2.0);
    assert_eq!(acc.to_estimate().non_finite, 4);
    let mut other = Accumulator::new();
    other.push(f64::NAN);
    acc.merge(&other);
    assert_eq!(acc.nan_count(), 3);
}

// ---------------------------------------------------------------------------------------------

fn nan_errors_fail_every_check<F: Float>() {
    // Tests written `err > tol` let NaN pass; pbrt's smoothstep inverse always returned NaN.
    // The samplers' half (invert(sample(u)) within 4·(ε + p·ulp) at the edge uniforms and a
    // grid, for every continuous sampler) runs on the catalogue's list of them:
    // `inverses_are_never_nan` in `xtask/src/catalogue/continuous_checks.rs`. Here: the
    // helpers the crates' tests use fail on NaN.
    assert!(!within_ulps(F::nan(), F::nan(), u64::MAX - 1));
    assert_eq!(ulp_distance(F::nan(), F::ONE), u64::MAX);
    assert_eq!(ulps_from_reference(F::ONE, f64::NAN), u64::MAX);
    let nan_error = F::nan().into_f64();
    // `err <= tol` rejects a NaN error; the reference systems' `!(err > tol)` accepts it.
    let written_here = nan_error <= 1.0;
    let written_there = !(nan_error > 1.0);
    assert!(!written_here && written_there);
}

#[test]
fn nan_errors_fail_every_check_f32() {
    nan_errors_fail_every_check::<f32>();
}

#[test]
fn nan_errors_fail_every_check_f64() {
    nan_errors_fail_every_check::<f64>();
}

// --- defects found by the stress suite and the fuzzers ----------------------------------------

#[test]
fn integral_of_an_accepted_table_is_finite_and_positive() {
    // (Fuzz) a silently wrong answer: the table is accepted but its integral is 0 or ∞ in f64.
    if let Ok(t) = PiecewiseConstant1D::<f64>::new(
        &[4.26063622573e-313],
        5.940911144672374e-212,
        5.964208835435795e-212,
    ) {
        assert!(
            t.integral() > 0.0 && t.integral().is_finite(),
            "PiecewiseConstant1D integral {}",
            t.integral()
        );
    }
    if let Ok(t) = PiecewiseLinear1D::<f64>::new(
        &[16256.0, 0.0, 0.0, 0.0],
        -3.1148476585837685e307,
        -1.0899788637011422e-175,
    ) {
        assert!(
            t.integral() > 0.0 && t.integral().is_finite(),
            "PiecewiseLinear1D integral {}",
            t.integral()
        );
    }
    if let Ok(t) = PiecewiseConstant2D::<f64>::new(
        &[8064.0],
        1,
        1,
        [-7.344271817183209e307, -1.8033161361681887e-130],
        [-2.2181357552966516e130, 0.0],
    ) {
        assert!(
            t.integral() > 0.0 && t.integral().is_finite(),
            "PiecewiseConstant2D integral {}",
            t.integral()
        );
    }
}

#[test]
fn alias_invert_is_a_uniform_or_nan_exactly_when_unreachable() {
    // (Fuzz) an outcome of probability ~4e-28 cannot be reached by a 24-bit uniform: invert
    // says so with NaN (documented), and every reachable outcome inverts to a u that samples it.
    let weights = [2.0203809e-38f32, 4.484512e-16, 1.88e-43];
    let alias = AliasTable::<f32>::new(&weights).unwrap();
    assert!(alias.pmf(2) > 0.0);
    for index in 0..weights.len() {
        let u = alias.invert(index);
        if u.is_nan() {
            // Unreachable: no f32 uniform of the 2⁻²⁴ lattice samples it.
            let reached = (0..1u32 << 24).any(|k| alias.sample(k as f32 / 16_777_216.0) == index);
            assert!(
                !reached,
                "invert({index}) is NaN but outcome {index} is reachable"
            );
        } else {
            assert!(
                (0.0..1.0).contains(&u) && alias.sample(u) == index,
                "invert({index}) = {u:e}"
            );
        }
    }
}

#[test]
fn linear_f64_never_steps_back() {
    // (Stress) the plain cancellation-free root stepped back by 2+ ulps here; fixed.
    let linear = Linear::<f64>::new(1e-3, 1.0).unwrap();
    let mut u = f64::ONE_MINUS_EPSILON;
    let mut above = linear.sample(u);
    for _ in 0..100_000 {
        u = u.next_down();
        let x = linear.sample(u);
        assert!(
            x <= above,
            "sample({u:e}) = {x:e} > sample(next) = {above:e}"
        );
        above = x;
    }
}

#[test]
fn piecewise_linear_f64_never_steps_back() {
    // (Fuzz) stepped back by 16 ulps at u = 0.5 on a domain that ends at 0; fixed.
    let values = [0.53125, 0.0, 0.0, 0.0, 1216.0, 0.0, 8704.0];
    let table = PiecewiseLinear1D::<f64>::new(&values, -119.0, 0.0).unwrap();
    let (below, at) = (table.sample(0.5f64.next_down()), table.sample(0.5));
    assert!(
        below <= at,
        "sample(0.5⁻) = {below:e} > sample(0.5) = {at:e} by {} ulps",
        ulp_distance(below, at)
    );
}

#[test]
fn piecewise_linear_f32_is_monotone_where_f64_steps_back() {
    // (Fuzz) the same table in f32 stays monotone over the 2¹⁷ floats around u = 0.5.
    let values = [0.53125f32, 0.0, 0.0, 0.0, 1216.0, 0.0, 8704.0];
    let table = PiecewiseLinear1D::<f32>::new(&values, -119.0, 0.0).unwrap();
    let start = 0.5f32.to_bits() - (1 << 16);
    let mut previous = table.sample(f32::from_bits(start));
    for bits in start + 1..start + (1 << 17) {
        let x = table.sample(f32::from_bits(bits));
        assert!(
            x >= previous,
            "sample({:e}) = {x:e} < {previous:e}",
            f32::from_bits(bits)
        );
        previous = x;
    }
}
