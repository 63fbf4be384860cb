//! The normal family ([`Normal`], [`StandardNormal`], [`LogNormal`]) and the logistic
//! ([`Logistic`], [`TrimmedLogistic`]), in f32 and f64: quantiles and cdf values against
//! 60-digit references (mpmath, embedded below), the edges `u = 0` and
//! `u = F::ONE_MINUS_EPSILON`, monotonicity over adjacent floats in both tails, round trips
//! `cdf(sample(u)) ≈ u` from `u = 2⁻¹⁰⁷⁴` to `1 − 2⁻⁵³`, mirror symmetry, normalization by
//! quadrature, independent values from statrs, typed errors and extreme parameters.
//! Deterministic: no random draws at run time.
//!
//! The reference tables (`normal_family/references.rs`) were computed with mpmath at 60 significant digits:
//! Φ(x) = erfc(−x/√2)/2; Φ⁻¹(u) by Newton's method on ln Φ(x) = ln u (for u > ½ as −Φ⁻¹(1 − u))
//! to 45 digits; the logit as ln(u/(1 − u)) and the trimmed logistic as s·ln(L/(1 − L)) with
//! L = σ(a/s) + u·(σ(b/s) − σ(a/s)). Each u is an exact binary value (printed so that it parses
//! back to the same float), and each result is stored rounded to f64, or as a double-double
//! (hi, lo) where ulp fractions are measured.
//!
//! Print the measured figures with
//! `cargo test -p mc-inversion --test normal_family -- --nocapture`.
//!
//! (Over 600 lines: each check covers the five samplers side by side, as one family sharing
//! one set of reference tables and one error measure; split per sampler, every check and
//! helper would be written five times.)

// Reference values are written with every digit mpmath gives, and one is ±π itself.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

#[path = "normal_family/references.rs"]
mod references;

use mc_core::ulp::{ulp_distance, ulps_from_reference};
use mc_core::{Float, Sampler};
use mc_inversion::{
    ContinuousSampler, InversionError, LogNormal, Logistic, Normal, StandardNormal, TrimmedLogistic,
};
use references::{
    CDF_F64, LOGIT_F64, QUANTILE_F64, QUANTILE_REFERENCE_FOR_F32_INPUTS, TRIMMED_F64,
};

/// The spacing of `F` at |x|.
fn ulp<F: Float>(x: F) -> f64 {
    let a = x.abs();
    a.next_up().into_f64() - a.into_f64()
}

/// `|computed − (hi + lo)|` in ulps of f64 at `hi`.
fn ulps_from_double_double(computed: f64, hi: f64, lo: f64) -> f64 {
    ((computed - hi) - lo).abs() / ulp(hi)
}

fn epsilon<F: Float>() -> f64 {
    F::ONE.next_up().into_f64() - 1.0
}

/// The smallest positive `F`.
fn smallest<F: Float>() -> F {
    F::from_f64(if F::MANTISSA_DIGITS == 24 {
        f64::from_bits(0x36a0_0000_0000_0000)
    } else {
        f64::from_bits(1)
    })
}

// ---------------------------------------------------------------------------------------------
// Exact quantiles.

/// REFERENCE.md's values, except Φ⁻¹(10⁻³⁰⁰): it lists −35.058064334903943, which is
/// Φ⁻¹(1.4692·10⁻²⁶⁹); the 60-digit value at 10⁻³⁰⁰ is −37.047096299361199237.
const KNOWN_QUANTILES: [(f64, f64); 5] = [
    (1e-300, -37.047_096_299_361_2),
    (1.110_223_024_625_156_5e-16, -8.209_536_151_601_387),
    (5.960_464_477_539_063e-8, -5.294_704_084_854_598),
    (1e-10, -6.361_340_902_404_056),
    (0.025, -1.959_963_984_540_054_2),
];

#[test]
fn known_quantiles_f64() {
    assert_eq!(KNOWN_QUANTILES[1].0, 2f64.powi(-53));
    assert_eq!(KNOWN_QUANTILES[2].0, 2f64.powi(-24));
    for &(u, expected) in &KNOWN_QUANTILES {
        let x: f64 = StandardNormal.sample(u);
        let distance = ulps_from_reference(x, expected);
        println!("Φ⁻¹({u:e}) = {x:.17} (f64): {distance} ulp from the reference");
        assert!(distance <= 2, "Φ⁻¹({u:e}) = {x:e}, {distance} ulp off");
        // Mirror: Φ⁻¹(1 − u) = −Φ⁻¹(u) where 1 − u is exact.
        if (1.0 - (1.0 - u)) == u {
            let mirrored: f64 = StandardNormal.sample(1.0 - u);
            assert_eq!(mirrored, -x);
        }
    }
}

#[test]
fn known_quantiles_f32() {
    for &(u, expected) in &KNOWN_QUANTILES {
        let u32 = u as f32;
        // 2⁻²⁴, 0.025 and 10⁻¹⁰ are f32 inputs too (rounded where they are not exact).
        if u32 == 0.0 {
            continue;
        }
        let x: f32 = StandardNormal.sample(u32);
        let reference = QUANTILE_REFERENCE_FOR_F32_INPUTS
            .iter()
            .find(|&&(v, _)| v == u32)
            .map(|&(_, z)| z)
            .unwrap_or(expected);
        let distance = ulps_from_reference(x, reference);
        println!("Φ⁻¹({u32:e}) = {x:.9} (f32): {distance} ulp");
        assert!(
            distance <= 1,
            "f32 Φ⁻¹({u32:e}) = {x:e}, {distance} ulp off"
        );
    }
}

/// The f64 quantile against the 345-point table: log-spaced and random `u` from 2⁻¹⁰⁷⁴ to
/// ½, random `u` in (0, 1), `1 − 2⁻ᵏ`, and the region switches of the approximation.
/// Measured: the tails (`min(u, 1 − u) < 0.075`, refined by a Newton step) within 0.97 ulp,
/// the centre (AS 241's rational, rewritten as `q·√(2π) + q·δ(r)`) within 2.08 ulp (at
/// u = 0.075, the edge of the centre, where δ is largest).
#[test]
fn quantile_table_f64() {
    let mut worst = [(0.0f64, 0.0f64); 2];
    for &(u, hi, lo) in QUANTILE_F64.iter() {
        let x: f64 = StandardNormal.sample(u);
        let error = ulps_from_double_double(x, hi, lo);
        let region = usize::from((u - 0.5).abs() > 0.425);
        if !(error <= worst[region].0) {
            worst[region] = (error, u);
        }
    }
    println!(
        "f64 quantile over {} points: centre {:.2} ulp at u = {:e}, tails {:.2} ulp at u = {:e}",
        QUANTILE_F64.len(),
        worst[0].0,
        worst[0].1,
        worst[1].0,
        worst[1].1
    );
    assert!(worst[0].0 <= 2.5, "{worst:?}");
    assert!(worst[1].0 <= 1.5, "{worst:?}");
}

/// The f32 quantile (computed in f64, rounded once): measured correctly rounded at all 250
/// points, asserted within 1 ulp.
#[test]
fn quantile_table_f32() {
    let mut worst = 0;
    for &(u, reference) in QUANTILE_REFERENCE_FOR_F32_INPUTS.iter() {
        let x: f32 = StandardNormal.sample(u);
        let distance = ulps_from_reference(x, reference);
        assert!(distance <= 1, "u = {u:e}: {x:e} vs {reference:e}");
        worst = worst.max(distance);
    }
    println!("f32 quantile: worst {worst} ulp from the correctly rounded value");
}

/// Φ against the 92-point table from x = −38.4 to 8.3. Measured: 2.29 ulp at worst, relative
/// to Φ(x) (so in the lower tail, relative accuracy down to 10⁻³²²).
#[test]
fn cdf_table_f64() {
    let mut worst = (0.0f64, 0.0f64);
    for &(x, hi, lo) in CDF_F64.iter() {
        let p: f64 = StandardNormal.cdf(x);
        let error = ulps_from_double_double(p, hi, lo);
        if !(error <= worst.0) {
            worst = (error, x);
        }
        let p32: f32 = StandardNormal.cdf(x as f32);
        if x as f32 as f64 == x && hi > 1e-37 {
            assert!(ulps_from_reference(p32, hi) <= 1, "f32 Φ({x:e}) = {p32:e}");
        }
    }
    println!("f64 cdf: worst {:.2} ulp at x = {:e}", worst.0, worst.1);
    assert!(worst.0 <= 3.0, "{worst:?}");
}

// ---------------------------------------------------------------------------------------------
// Edges.

fn edges<F: Float>() {
    // u = 0 is read as the smallest positive F; the top uniform mirrors 2⁻ᵖ.
    let (lowest, top): (F, F) = (
        StandardNormal.sample(F::ZERO),
        StandardNormal.sample(F::ONE_MINUS_EPSILON),
    );
    let at_smallest: F = StandardNormal.sample(smallest::<F>());
    assert_eq!(lowest, at_smallest);
    let (expected_lowest, expected_top) = if F::MANTISSA_DIGITS == 24 {
        (-14.121_426_613_350_499, 5.294_704_084_854_598)
    } else {
        (-38.467_405_617_144_344, 8.209_536_151_601_387)
    };
    assert!(
        ulps_from_reference(lowest, expected_lowest) <= 4,
        "{lowest:e}"
    );
    assert!(ulps_from_reference(top, expected_top) <= 2, "{top:e}");
    let normal = Normal::<F>::new(F::from_f64(-3.0), F::from_f64(0.25)).unwrap();
    let logistic = Logistic::<F>::new(F::from_f64(2.0), F::from_f64(0.5)).unwrap();
    let log_normal = LogNormal::<F>::new(F::from_f64(0.5), F::from_f64(2.0)).unwrap();
    let pi = F::PI;
    let trimmed = TrimmedLogistic::<F>::new(F::from_f64(0.1), -pi, pi).unwrap();
    let samplers: [&dyn ContinuousSampler<F>; 5] =
        [&StandardNormal, &normal, &logistic, &log_normal, &trimmed];
    for (index, s) in samplers.iter().enumerate() {
        let (lo, hi) = s.support();
        for u in [
            F::ZERO,
            smallest::<F>(),
            F::min_positive_value(),
            F::from_f64(0.5),
            F::ONE_MINUS_EPSILON,
        ] {
            let x = s.sample(u);
            assert!(
                x.is_finite() && x >= lo && x <= hi,
                "sampler {index} [{}]: u = {u:e} gives {x:e}",
                F::NAME
            );
            let p = s.pdf(x);
            assert!(p.is_finite() && p >= F::ZERO);
            let v = s.invert(x);
            assert!(v >= F::ZERO && v < F::ONE, "{v:e}");
        }
        assert!(s.cdf(F::nan()).is_nan() && s.invert(F::nan()).is_nan());
        assert_eq!(s.pdf(F::nan()), F::ZERO);
        assert_eq!(s.cdf(F::infinity()), F::ONE);
        assert_eq!(s.cdf(F::neg_infinity()), F::ZERO);
        assert_eq!(s.invert(F::infinity()), F::ONE_MINUS_EPSILON);
    }
    // The deepest samples' density is still positive at these parameters.
    assert!(normal.pdf(normal.min_sample()) > F::ZERO);
    assert!(logistic.pdf(logistic.sample(F::ZERO)) >= F::ZERO);
    assert_eq!(trimmed.sample(F::ZERO), -pi);
    assert!(trimmed.pdf(trimmed.sample(F::ZERO)) > F::ZERO);
    assert_eq!(trimmed.sample(F::HALF), F::ZERO);
}

#[test]
fn edges_f32() {
    edges::<f32>();
}

#[test]
fn edges_f64() {
    edges::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Monotonicity over adjacent floats.

/// Steps `count` adjacent floats up from each start and returns, per sampler, the largest
/// step back `sample(u) − sample(u⁺) > 0` in ulps of the sample and how many steps went back.
/// The starts are both tails, the approximation's region switches (|u − ½| = 0.425,
/// min(u, 1 − u) = e⁻²⁵), the subnormal boundary, ½ and the top; then a log grid across each
/// tail, which must be strictly monotone.
fn steps_back<F: Float>(count: usize) -> Vec<(&'static str, u64, usize)> {
    let normal = Normal::<F>::new(F::from_f64(1.0), F::from_f64(3.0)).unwrap();
    let log_normal = LogNormal::<F>::new(F::ZERO, F::from_f64(0.7)).unwrap();
    let logistic = Logistic::<F>::new(F::ZERO, F::from_f64(2.0)).unwrap();
    let pi = F::PI;
    let trimmed = TrimmedLogistic::<F>::new(F::from_f64(0.3), -pi, pi).unwrap();
    let samplers: [(&'static str, &dyn ContinuousSampler<F>); 5] = [
        ("StandardNormal", &StandardNormal),
        ("Normal", &normal),
        ("LogNormal", &log_normal),
        ("Logistic", &logistic),
        ("TrimmedLogistic", &trimmed),
    ];
    let starts = [
        0.0,
        smallest::<F>().into_f64() * 1000.0,
        F::min_positive_value().into_f64(),
        1e-30,
        1.388_794_386_496_4e-11,
        0.075,
        0.25,
        0.5,
        0.925,
        1.0 - 1.388_794_386_496_4e-11,
        0.75,
        0.999_999,
    ];
    let mut results = Vec::new();
    for (name, s) in samplers {
        let (mut worst, mut backs) = (0u64, 0usize);
        for &start in &starts {
            // Start a little below the point so that it is crossed.
            let mut u = F::from_f64(start);
            for _ in 0..count / 2 {
                if u > F::ZERO {
                    u = u.next_down();
                }
            }
            let mut previous = s.sample(u);
            for _ in 0..count {
                let next = u.next_up();
                if next >= F::ONE {
                    break;
                }
                let x = s.sample(next);
                assert!(!x.is_nan());
                if x < previous {
                    worst = worst.max(ulp_distance(x, previous));
                    backs += 1;
                }
                previous = x;
                u = next;
            }
        }
        let mut previous = s.sample(F::ZERO);
        for k in 0..=4000 {
            let t = f64::from(k) / 4000.0;
            let u = F::from_f64(smallest::<F>().into_f64().powf(1.0 - t) * 0.5f64.powf(t));
            let x = s.sample(u);
            assert!(x >= previous, "{name}: u = {u:e}");
            previous = x;
        }
        for k in (0..=4000).rev() {
            let t = f64::from(k) / 4000.0;
            let u = F::ONE - F::from_f64((epsilon::<F>() / 2.0).powf(1.0 - t) * 0.5f64.powf(t));
            let x = s.sample(u);
            assert!(x >= previous, "{name}: u = {u:e}");
            previous = x;
        }
        println!(
            "{name} [{}]: {backs} steps back in {} adjacent pairs, the largest {worst} ulp",
            F::NAME,
            count * starts.len()
        );
        results.push((name, worst, backs));
    }
    results
}

/// f32: computed in f64 and rounded once, every sampler is monotone over adjacent floats.
#[test]
fn monotone_over_adjacent_floats_f32() {
    for (name, worst, _) in steps_back::<f32>(4000) {
        assert_eq!(worst, 0, "{name}");
    }
}

/// f64: the logistics are monotone over adjacent floats (measured), and so are the normal
/// family's tails (refined to within an ulp); in the centre (|u − ½| ≤ 0.425) the rational's
/// rounding noise of up to 2 ulps can exceed what the quantile moves per input step, so
/// adjacent inputs there may step back by an ulp or two (measured: 2 for Φ⁻¹, 4 for μ + σ·Φ⁻¹
/// with μ = 1, σ = 3, in 0.1% of the adjacent pairs tried). The log grids of `steps_back`
/// (steps far above an ulp) are strictly monotone.
#[test]
fn monotone_over_adjacent_floats_f64() {
    for (name, worst, _) in steps_back::<f64>(4000) {
        let bound = if name.contains("Logistic") { 0 } else { 4 };
        assert!(worst <= bound, "{name}: {worst} ulp");
    }
}

// ---------------------------------------------------------------------------------------------
// Round trips.

/// `|cdf(sample(u)) − u|` over log-spaced `u` from the smallest positive float to ½ and
/// `1 − 2⁻ᵏ` up to the top, relative to `ε·u + p(x)·ulp(x) + smallest`: the rounding of the
/// sample alone moves the cdf by `p(x)·ulp(x)/2`, a cdf value near `u` is resolved to `ε·u`
/// (near 1, to ε), and `smallest` is the resolution of subnormal results. `ln_unit(x)` is
/// `ln(p(x)·ulp(x))` from the closed form, since in the far tails `p(x)·ulp(x)` underflows
/// while its ratio to `u` does not. Returns the worst ratio.
fn round_trip<F: Float>(s: &dyn ContinuousSampler<F>, ln_unit: &dyn Fn(F) -> f64) -> f64 {
    let eps = epsilon::<F>();
    let tiny = smallest::<F>().into_f64();
    let mut us: Vec<F> = Vec::new();
    for k in 0..=3000 {
        let t = f64::from(k) / 3000.0;
        us.push(F::from_f64(tiny.powf(1.0 - t) * 0.5f64.powf(t)));
        us.push(F::ONE - F::from_f64((eps / 2.0).powf(1.0 - t) * 0.5f64.powf(t)));
    }
    us.push(F::ZERO);
    us.push(F::ONE_MINUS_EPSILON);
    let mut worst = 0.0f64;
    for u in us {
        let x = s.sample(u);
        let v = s.invert(x).into_f64();
        let u_read = if u == F::ZERO { tiny } else { u.into_f64() };
        // Everything relative to u.
        let unit = eps + (ln_unit(x) - u_read.ln()).exp() + tiny / u_read;
        let error = ((v - u_read) / u_read).abs() / unit;
        assert!(error.is_finite(), "u = {u:e}: x = {x:e}, invert = {v:e}");
        worst = worst.max(error);
    }
    worst
}

/// The spacing that `x = μ + σ·z` is rounded to: ulp of `|x| + |μ|` (where x nears 0 the sum
/// cancels, exactly, but keeps the rounding of σ·z, an ulp of μ).
fn location_ulp<F: Float>(x: F, mean: f64) -> f64 {
    ulp(F::from_f64(x.into_f64().abs() + mean.abs()))
}

/// `ln(p(x)·ulp(x))` for N(μ, σ²), from the closed form, with ulp(x) as in [`location_ulp`].
fn normal_ln_unit<F: Float>(mean: f64, sigma: f64) -> impl Fn(F) -> f64 {
    move |x: F| {
        let z = (x.into_f64() - mean) / sigma;
        -0.5 * z * z - 0.918_938_533_204_672_8 - sigma.ln() + location_ulp(x, mean).ln()
    }
}

/// The log-normal's sample carries the quantile's error in z, σ·|z|·ulp(z) relative in x, so
/// its unit is the cdf's change for one ulp of z plus one ulp of x.
fn log_normal_ln_unit<F: Float>(mu: f64, sigma: f64) -> impl Fn(F) -> f64 {
    move |x: F| {
        let x = x.into_f64();
        let z = (x.ln() - mu) / sigma;
        -0.5 * z * z - 0.918_938_533_204_672_8
            + (ulp(F::from_f64(z)) + ulp(F::from_f64(x)) / (sigma * x)).ln()
    }
}

/// `ln(p(x)·ulp(x))` for the logistic of mean μ, scale s.
fn logistic_ln_unit<F: Float>(mean: f64, scale: f64) -> impl Fn(F) -> f64 {
    move |x: F| {
        let z = ((x.into_f64() - mean) / scale).abs();
        -z - 2.0 * (-z).exp().ln_1p() - scale.ln() + location_ulp(x, mean).ln()
    }
}

/// The stated round-trip bound of the normal family, in the units of [`round_trip`]: the
/// quantile's error (≤ 2.1 ulp of z), the cdf's (≤ 2.3 ulp of u), and the roundings of the
/// sample and of the standardization `(x − μ)/σ`, half a unit each. Measured: 1.76.
const NORMAL_BOUND: f64 = 6.0;
/// The logistics': a few roundings in the sample and the cdf. Measured: 1.34.
const LOGISTIC_BOUND: f64 = 4.0;

fn round_trips<F: Float>() {
    let mut worst_seen = [0.0f64; 2];
    let mut check = |name: String, s: &dyn ContinuousSampler<F>, ln_unit: &dyn Fn(F) -> f64| {
        let worst = round_trip(s, ln_unit);
        println!("{name} [{}]: round trip {worst:.3}", F::NAME);
        let (bound, slot) = if name.contains("Logistic") {
            (LOGISTIC_BOUND, 1)
        } else {
            (NORMAL_BOUND, 0)
        };
        assert!(worst <= bound, "{name} [{}]: {worst} > {bound}", F::NAME);
        worst_seen[slot] = worst_seen[slot].max(worst);
    };
    let mut normals = vec![(0.0, 1.0), (1.0, 3.0), (-2.0, 1e-3), (1e4, 0.5)];
    if F::MANTISSA_DIGITS == 53 {
        normals.extend([(0.0, 1e-300), (0.0, 1e300)]);
    }
    for (mean, sigma) in normals {
        let s = Normal::<F>::new(F::from_f64(mean), F::from_f64(sigma)).unwrap();
        let (mean, sigma) = (s.mean().into_f64(), s.sigma().into_f64());
        check(
            format!("Normal({mean:e}, {sigma:e})"),
            &s,
            &normal_ln_unit(mean, sigma),
        );
    }
    check(
        "StandardNormal".into(),
        &StandardNormal,
        &normal_ln_unit(0.0, 1.0),
    );
    for (mu, sigma) in [(0.0, 0.5), (1.0, 0.01), (-3.0, 4.0)] {
        let s = LogNormal::<F>::new(F::from_f64(mu), F::from_f64(sigma)).unwrap();
        let (mu, sigma) = (s.mu().into_f64(), s.sigma().into_f64());
        check(
            format!("LogNormal({mu}, {sigma})"),
            &s,
            &log_normal_ln_unit(mu, sigma),
        );
    }
    for (mean, scale) in [(0.0, 1.0), (5.0, 0.01), (-1e3, 7.0)] {
        let s = Logistic::<F>::new(F::from_f64(mean), F::from_f64(scale)).unwrap();
        let (mean, scale) = (s.mean().into_f64(), s.scale().into_f64());
        check(
            format!("Logistic({mean}, {scale})"),
            &s,
            &logistic_ln_unit(mean, scale),
        );
    }
    let pi = F::PI;
    for (scale, a, b) in [
        (F::from_f64(0.3), -pi, pi),
        (F::ONE, F::TWO, F::from_f64(10.0)),
        (F::ONE, F::from_f64(-8.0), F::from_f64(-7.9)),
        (F::from_f64(0.05), F::from_f64(-0.3), F::ONE),
    ] {
        let s = TrimmedLogistic::<F>::new(scale, a, b).unwrap();
        // The trimmed density is the logistic's over the mass Z; ln_unit relative to u
        // needs p(x)·ulp(x) = p_logistic(x)·ulp(x)/Z.
        let mass = s.pdf(F::ZERO.max(a).min(b)).into_f64();
        let z_mass = Sampler::<f64>::pdf(
            &Logistic::<f64>::new(0.0, scale.into_f64()).unwrap(),
            F::ZERO.max(a).min(b).into_f64(),
        ) / mass;
        let inner = logistic_ln_unit::<F>(0.0, scale.into_f64());
        let ln_unit = move |x: F| inner(x) - z_mass.ln();
        check(format!("TrimmedLogistic({scale}, {a}, {b})"), &s, &ln_unit);
    }
    println!(
        "worst round trips [{}]: normal family {:.3}, logistics {:.3}",
        F::NAME,
        worst_seen[0],
        worst_seen[1]
    );
}

#[test]
fn round_trips_f32() {
    round_trips::<f32>();
}

#[test]
fn round_trips_f64() {
    round_trips::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Symmetry.

fn symmetry<F: Float>() {
    let logistic = Logistic::<F>::new(F::ZERO, F::from_f64(0.7)).unwrap();
    let normal = Normal::<F>::new(F::ZERO, F::from_f64(2.5)).unwrap();
    let mut checked = 0;
    for k in 1..20_000u32 {
        // Multiples of 2⁻¹⁵ and a log grid: 1 − u is exact for all of them in both types
        // where the test below says so.
        let u = if k < 10_000 {
            F::from_f64(f64::from(k) / 32_768.0)
        } else {
            F::from_f64(2f64.powf(-(f64::from(k - 10_000)) / 100.0))
        };
        if !(u < F::ONE) || F::ONE - (F::ONE - u) != u {
            continue;
        }
        let v = F::ONE - u;
        let (a, b): (F, F) = (StandardNormal.sample(u), StandardNormal.sample(v));
        assert_eq!(a, -b, "Φ⁻¹ at u = {u:e}");
        assert_eq!(normal.sample(u), -normal.sample(v));
        assert_eq!(
            logistic.sample(u),
            -logistic.sample(v),
            "logit at u = {u:e}"
        );
        checked += 1;
    }
    assert!(checked > 10_000);
}

#[test]
fn symmetry_f32() {
    symmetry::<f32>();
}

#[test]
fn symmetry_f64() {
    symmetry::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Normalization.

/// Composite Simpson's rule with `n` (even) intervals, accumulated in f64.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut sum = f(a) + f(b);
    for i in 1..n {
        let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
        sum += weight * f(a + h * i as f64);
    }
    sum * h / 3.0
}

fn pdf_integrates_to_one<F: Float>() {
    let tolerance = if F::MANTISSA_DIGITS == 24 {
        2e-6
    } else {
        1e-10
    };
    let p = |s: &dyn ContinuousSampler<F>, x: f64| s.pdf(F::from_f64(x)).into_f64();
    let normal = Normal::<F>::new(F::from_f64(3.0), F::TWO).unwrap();
    let logistic = Logistic::<F>::new(F::from_f64(-1.0), F::from_f64(0.5)).unwrap();
    let log_normal = LogNormal::<F>::new(F::ZERO, F::HALF).unwrap();
    let pi = F::PI.into_f64();
    let cases: [(&str, &dyn ContinuousSampler<F>, f64, f64); 8] = [
        ("StandardNormal", &StandardNormal, -40.0, 40.0),
        ("Normal(3, 2)", &normal, 3.0 - 80.0, 3.0 + 80.0),
        ("Logistic(−1, 0.5)", &logistic, -1.0 - 40.0, -1.0 + 40.0),
        ("LogNormal(0, 0.5)", &log_normal, 0.0, 2e3),
        (
            "TrimmedLogistic(0.3, −π, π)",
            &TRIMMED_SYMMETRIC.with(F::PI),
            -pi,
            pi,
        ),
        (
            "TrimmedLogistic(1, 2, 10)",
            &TRIMMED_RIGHT.with(F::PI),
            2.0,
            10.0,
        ),
        (
            "TrimmedLogistic(1, −8, −7.9)",
            &TRIMMED_NARROW.with(F::PI),
            -8.0,
            -7.9,
        ),
        (
            "TrimmedLogistic(0.05, −0.3, 1)",
            &TRIMMED_SHARP.with(F::PI),
            -0.3,
            1.0,
        ),
    ];
    for (name, s, a, b) in cases {
        let integral = simpson(|x| p(s, x), a, b, 200_000);
        println!("{name} [{}]: ∫pdf = {integral:.12}", F::NAME);
        assert!((integral - 1.0).abs() <= tolerance, "{name}: {integral}");
        // The cdf is the integral of the pdf, at a few points inside.
        for t in [0.2, 0.5, 0.7] {
            let x = a + t * (b - a);
            let partial = simpson(|y| p(s, y), a, x, 100_000);
            let cdf = s.cdf(F::from_f64(x)).into_f64();
            assert!(
                (cdf - partial).abs() <= tolerance,
                "{name}: cdf({x}) = {cdf} vs ∫ = {partial}"
            );
        }
    }
}

/// Trimmed logistics shared by tests (built for either float type).
struct TrimmedCase(f64, f64, f64);
const TRIMMED_SYMMETRIC: TrimmedCase = TrimmedCase(0.3, f64::NAN, f64::NAN);
const TRIMMED_RIGHT: TrimmedCase = TrimmedCase(1.0, 2.0, 10.0);
const TRIMMED_NARROW: TrimmedCase = TrimmedCase(1.0, -8.0, -7.9);
const TRIMMED_SHARP: TrimmedCase = TrimmedCase(0.05, -0.3, 1.0);

impl TrimmedCase {
    /// NaN ends stand for ±π in `F`.
    fn with<F: Float>(&self, pi: F) -> TrimmedLogistic<F> {
        let (a, b) = if self.1.is_nan() {
            (-pi, pi)
        } else {
            (F::from_f64(self.1), F::from_f64(self.2))
        };
        TrimmedLogistic::new(F::from_f64(self.0), a, b).unwrap()
    }
}

#[test]
fn pdf_integrates_to_one_f32() {
    pdf_integrates_to_one::<f32>();
}

#[test]
fn pdf_integrates_to_one_f64() {
    pdf_integrates_to_one::<f64>();
}

// ---------------------------------------------------------------------------------------------
// Independent values.

/// statrs (its own erfc-based implementations) for the normal and log-normal cdf and pdf.
#[test]
fn agrees_with_statrs() {
    use statrs::distribution::{Continuous, ContinuousCDF};
    let reference = statrs::distribution::Normal::new(1.5, 0.75).unwrap();
    let normal = Normal::<f64>::new(1.5, 0.75).unwrap();
    let log_reference = statrs::distribution::LogNormal::new(0.25, 0.5).unwrap();
    let log_normal = LogNormal::<f64>::new(0.25, 0.5).unwrap();
    let mut worst = [0.0f64; 4];
    for k in 0..=400 {
        let x = -8.0 + f64::from(k) * 0.05;
        let relative = |a: f64, b: f64| ((a - b) / b).abs();
        worst[0] = worst[0].max(relative(normal.cdf(x), reference.cdf(x)));
        worst[1] = worst[1].max(relative(normal.pdf(x), reference.pdf(x)));
        let y = f64::from(k + 1) * 0.02;
        worst[2] = worst[2].max(relative(log_normal.cdf(y), log_reference.cdf(y)));
        worst[3] = worst[3].max(relative(log_normal.pdf(y), log_reference.pdf(y)));
    }
    println!(
        "relative to statrs: normal cdf {:.2e}, pdf {:.2e}; log-normal cdf {:.2e}, pdf {:.2e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    // statrs's tail is good to about 10⁻¹⁰ relative (ours is checked to a few ulps against
    // 60-digit values above); x = −8 is z = −12.7, Φ ≈ 3·10⁻³⁷.
    for w in worst {
        assert!(w <= 1e-9, "{worst:?}");
    }
    // Its quantile, in the centre, where it is accurate.
    for k in 1..100 {
        let u = f64::from(k) / 100.0;
        let ours = normal.sample(u);
        assert!((ours - reference.inverse_cdf(u)).abs() <= 1e-12, "u = {u}");
    }
}

/// The logit against 60-digit values: `Logistic(0, 1).sample(u) = ln(u/(1 − u))`. Measured:
/// within 1 ulp everywhere, ½ ± ulp included (where `ln u − ln(1 − u)` would lose every digit).
#[test]
fn logit_table_f64() {
    let logistic = Logistic::<f64>::new(0.0, 1.0).unwrap();
    let mut worst = 0.0f64;
    for &(u, hi, lo) in LOGIT_F64.iter() {
        let x = logistic.sample(u);
        let error = if hi == 0.0 {
            x.abs()
        } else {
            ulps_from_double_double(x, hi, lo)
        };
        worst = worst.max(error);
    }
    println!("logit: worst {worst:.2} ulp");
    assert!(worst <= 2.0, "{worst}");
    // f32: within 1 ulp of the f64 value.
    let logistic32 = Logistic::<f32>::new(0.0, 1.0).unwrap();
    for &(u, _, _) in LOGIT_F64.iter() {
        let u32 = u as f32;
        if u32 == 0.0 || u32 >= 1.0 {
            continue;
        }
        let reference = logistic.sample(f64::from(u32));
        assert!(ulps_from_reference(logistic32.sample(u32), reference) <= 1);
    }
}

/// TrimmedLogistic(0.3, −π, π) against 60-digit values of `s·ln(L/(1 − L))`,
/// `L = σ(−π/s) + u·Z`. Measured: within 2 ulp of x, or 2⁻⁵²·s absolute near x = 0.
#[test]
fn trimmed_logistic_table_f64() {
    let trimmed = TRIMMED_SYMMETRIC.with(core::f64::consts::PI);
    let mut worst = 0.0f64;
    for &(u, reference) in TRIMMED_F64.iter() {
        let x = trimmed.sample(u);
        let error = (x - reference).abs() / (ulp(reference) + 0.3 * f64::EPSILON);
        worst = worst.max(error);
    }
    println!("trimmed logistic: worst {worst:.2} units of ulp(x) + εs");
    assert!(worst <= 4.0, "{worst}");
}

// ---------------------------------------------------------------------------------------------
// f32 against f64.

/// The same distribution in both float types.
type Pair = (
    Box<dyn ContinuousSampler<f32>>,
    Box<dyn ContinuousSampler<f64>>,
);

/// Every f32 sample within 1 ulp of the f64 sampler's (same parameters) rounded to f32.
#[test]
fn f32_matches_f64() {
    let pi32 = core::f32::consts::PI;
    let pairs: Vec<Pair> = vec![
        (Box::new(StandardNormal), Box::new(StandardNormal)),
        (
            Box::new(Normal::<f32>::new(2.0, 0.5).unwrap()),
            Box::new(Normal::<f64>::new(2.0, 0.5).unwrap()),
        ),
        (
            Box::new(LogNormal::<f32>::new(0.5, 1.5).unwrap()),
            Box::new(LogNormal::<f64>::new(0.5, 1.5).unwrap()),
        ),
        (
            Box::new(Logistic::<f32>::new(-1.0, 3.0).unwrap()),
            Box::new(Logistic::<f64>::new(-1.0, 3.0).unwrap()),
        ),
        (
            Box::new(TrimmedLogistic::<f32>::new(4.28, -pi32, pi32).unwrap()),
            Box::new(
                TrimmedLogistic::<f64>::new(f64::from(4.28f32), f64::from(-pi32), f64::from(pi32))
                    .unwrap(),
            ),
        ),
        (
            Box::new(TrimmedLogistic::<f32>::new(0.3, -pi32, pi32).unwrap()),
            Box::new(TrimmedLogistic::<f64>::new(0.3, f64::from(-pi32), f64::from(pi32)).unwrap()),
        ),
    ];
    for (index, (single, double)) in pairs.iter().enumerate() {
        let mut worst = 0;
        for k in 0..(1u32 << 16) {
            let u = k as f32 / 65_536.0 + 1.0 / 131_072.0;
            let distance = ulp_distance(single.sample(u), double.sample(f64::from(u)) as f32);
            worst = worst.max(distance);
        }
        for u in [0.0f32, 1e-45, 1e-30, f32::ONE_MINUS_EPSILON] {
            let distance = ulp_distance(
                single.sample(u),
                double.sample(f64::from(u).max(1e-45f32 as f64)) as f32,
            );
            worst = worst.max(distance);
        }
        println!("pair {index}: f32 vs f64 {worst} ulp");
        assert!(worst <= 1, "pair {index}: {worst} ulp");
    }
}

// ---------------------------------------------------------------------------------------------
// Parameters.

/// `result` is `InvalidParameter` naming `name` with `value` (NaN matches NaN), and its message
/// names both and says what a valid value is.
#[track_caller]
fn assert_invalid<T: core::fmt::Debug>(result: Result<T, InversionError>, name: &str, value: f64) {
    match result {
        Err(InversionError::InvalidParameter {
            name: found,
            value: found_value,
            requirement,
        }) => {
            assert_eq!(found, name);
            assert!(
                found_value == value || (found_value.is_nan() && value.is_nan()),
                "{found_value} vs {value}"
            );
            assert!(
                requirement.starts_with("must") || requirement.starts_with("at most"),
                "{requirement}"
            );
        }
        other => panic!("expected InvalidParameter `{name}` = {value}, got {other:?}"),
    }
}

#[test]
fn typed_errors() {
    for sigma in [0.0, -1.0, f64::INFINITY, 1e307, 5e-324] {
        assert_invalid(Normal::<f64>::new(0.0, sigma), "sigma", sigma);
    }
    assert!(matches!(
        Normal::<f64>::new(f64::NAN, 1.0),
        Err(InversionError::InvalidParameter { name: "mean", .. })
    ));
    assert!(matches!(
        Normal::<f64>::new(0.0, f64::NAN),
        Err(InversionError::InvalidParameter { name: "sigma", .. })
    ));
    assert_invalid(
        Normal::<f64>::new(f64::INFINITY, 1.0),
        "mean",
        f64::INFINITY,
    );
    // f32: 14.2σ overflows at σ = 3e37; the peak density overflows below σ ≈ 1.2e-39.
    assert_invalid(Normal::<f32>::new(0.0, 3e37), "sigma", f64::from(3e37f32));
    assert_invalid(Normal::<f32>::new(0.0, 1e-40), "sigma", f64::from(1e-40f32));
    assert!(Normal::<f32>::new(0.0, 1e37).is_ok() && Normal::<f32>::new(0.0, 1e-38).is_ok());
    // Log-normal.
    assert_invalid(
        LogNormal::<f64>::new(f64::INFINITY, 1.0),
        "mu",
        f64::INFINITY,
    );
    assert_invalid(LogNormal::<f64>::new(0.0, 0.0), "sigma", 0.0);
    assert_invalid(LogNormal::<f64>::new(0.0, 100.0), "sigma", 100.0);
    assert_invalid(LogNormal::<f32>::new(0.0, 20.0), "sigma", 20.0);
    assert_invalid(LogNormal::<f64>::new(705.0, 1.0), "sigma", 1.0);
    assert!(LogNormal::<f64>::new(0.0, 10.0).is_ok());
    // Logistic.
    assert!(matches!(
        Logistic::<f64>::new(f64::NAN, 1.0),
        Err(InversionError::InvalidParameter { name: "mean", .. })
    ));
    for scale in [0.0, -2.0, f64::INFINITY, 1e306, 1e-320] {
        assert_invalid(Logistic::<f64>::new(0.0, scale), "scale", scale);
    }
    assert!(Logistic::<f64>::new(0.0, 1e300).is_ok());
    // Trimmed logistic.
    assert_eq!(
        TrimmedLogistic::<f64>::new(1.0, 1.0, 1.0),
        Err(InversionError::InvalidDomain { min: 1.0, max: 1.0 })
    );
    assert_eq!(
        TrimmedLogistic::<f64>::new(1.0, 2.0, -2.0),
        Err(InversionError::InvalidDomain {
            min: 2.0,
            max: -2.0
        })
    );
    assert!(matches!(
        TrimmedLogistic::<f64>::new(1.0, f64::NAN, 1.0),
        Err(InversionError::InvalidDomain { .. })
    ));
    assert_invalid(TrimmedLogistic::<f64>::new(0.0, -1.0, 1.0), "scale", 0.0);
    // So far out in the tail that the density at the ends underflows.
    assert_invalid(TrimmedLogistic::<f64>::new(1.0, 800.0, 801.0), "scale", 1.0);
    assert_invalid(TrimmedLogistic::<f32>::new(1.0, 800.0, 801.0), "scale", 1.0);
    // Its density is evaluated in f64, so an f32 interval at 120 s is fine.
    assert!(TrimmedLogistic::<f32>::new(1.0, 120.0, 121.0).is_ok());
    assert!(TrimmedLogistic::<f64>::new(1.0, 600.0, 601.0).is_ok());
    // Every error says what is wrong.
    let message = Normal::<f64>::new(0.0, -1.0).unwrap_err().to_string();
    assert!(message.contains("sigma"), "{message}");
}

/// σ = 10⁻³⁰⁰ and 10³⁰⁰ in f64: the quantile scales exactly, the density and the cdf follow.
#[test]
fn extreme_sigma_f64() {
    for sigma in [1e-300, 1e300] {
        let normal = Normal::<f64>::new(0.0, sigma).unwrap();
        let x = normal.sample(0.025);
        let expected = -1.959_963_984_540_054_2 * sigma;
        assert!(
            ((x - expected) / expected).abs() <= 4.0 * f64::EPSILON,
            "{x:e}"
        );
        assert!((normal.cdf(x) - 0.025).abs() <= 1e-16);
        let peak = normal.pdf(0.0);
        assert!(((peak * sigma) - 0.398_942_280_401_432_7).abs() <= 1e-16);
        assert!(normal.min_sample().is_finite() && normal.max_sample().is_finite());
        assert!(normal.ln_pdf(normal.min_sample()).is_finite());
    }
    // σ = 10⁻³⁰⁰ around a mean: samples collapse onto representable neighbours of the mean,
    // still monotone and finite.
    let narrow = Normal::<f64>::new(1.0, 1e-300).unwrap();
    assert_eq!(narrow.sample(0.0), 1.0);
    assert!(narrow.pdf(1.0).is_finite() && narrow.pdf(1.0) > 1e299);
}

#[cfg(feature = "rand")]
#[test]
fn rand_distribution() {
    use rand::SeedableRng;
    use rand::distr::Distribution;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(15);
    let normal = Normal::<f64>::new(0.0, 1.0).unwrap();
    let mean: f64 = (0..10_000)
        .map(|_| Distribution::sample(&normal, &mut rng))
        .sum::<f64>()
        / 10_000.0;
    // σ/√n = 0.01: a 5σ band, false alarm rate 6·10⁻⁷ (and the seed is fixed).
    assert!(mean.abs() <= 0.05, "{mean}");
    let x: f32 = Distribution::<f32>::sample(&StandardNormal, &mut rng);
    assert!(x.is_finite());
    let trimmed = TrimmedLogistic::<f32>::new(0.3, -1.0, 1.0).unwrap();
    let y = Distribution::sample(&trimmed, &mut rng);
    assert!((-1.0..=1.0).contains(&y));
}
