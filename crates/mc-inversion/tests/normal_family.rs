//! The normal family ([`Normal`], [`StandardNormal`], [`LogNormal`]) and the logistic
//! ([`Logistic`], [`TrimmedLogistic`]), in f32 and f64: quantiles and cdf values against
//! 60-digit references (mpmath, embedded below), the edges `u = 0` and
//! `u = F::ONE_MINUS_EPSILON`, monotonicity over adjacent floats in both tails, round trips
//! `cdf(sample(u)) ≈ u` from `u = 2⁻¹⁰⁷⁴` to `1 − 2⁻⁵³`, mirror symmetry, normalization by
//! quadrature, independent values from statrs, typed errors and extreme parameters.
//! Deterministic: no random draws at run time.
//!
//! The reference tables at the end were computed with mpmath at 60 significant digits:
//! Φ(x) = erfc(−x/√2)/2; Φ⁻¹(u) by Newton's method on ln Φ(x) = ln u (for u > ½ as −Φ⁻¹(1 − u))
//! to 45 digits; the logit as ln(u/(1 − u)) and the trimmed logistic as s·ln(L/(1 − L)) with
//! L = σ(a/s) + u·(σ(b/s) − σ(a/s)). Each u is an exact binary value (printed so that it parses
//! back to the same float), and each result is stored rounded to f64, or as a double-double
//! (hi, lo) where ulp fractions are measured.
//!
//! Print the measured figures with
//! `cargo test -p mc-inversion --test normal_family -- --nocapture`.

// The reference tables are printed with every digit mpmath gives, and contain ±π itself.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use mc_core::ulp::{ulp_distance, ulps_from_reference};
use mc_core::{Float, Sampler};
use mc_inversion::{
    ContinuousSampler, InversionError, LogNormal, Logistic, Normal, StandardNormal, TrimmedLogistic,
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

// ---------------------------------------------------------------------------------------------
// Reference tables (mpmath, 60 digits; the script is described in the module docs).

/// (u, Φ⁻¹(u) as a double-double hi + lo), from mpmath at 60 digits.
#[rustfmt::skip]
const QUANTILE_F64: [(f64, f64, f64); 345] = [
    (5e-324, -38.467405617144344, -2.3296300030457233e-15),
    (3.775e-321, -38.29455776108096, 2.3128978580458213e-15),
    (2.873e-320, -38.24155676462139, 2.309322986372045e-15),
    (1.40063e-318, -38.13985452706314, 2.588045411962141e-15),
    (8.289046e-317, -38.03278749452222, 7.273384768072112e-16),
    (8.691694759794e-311, -37.666780465078375, -4.638325296452505e-16),
    (3.96995526148205e-310, -37.626460711262624, 2.336342474384241e-16),
    (1.022002952457314e-308, -37.54009557294087, 2.7827196656835247e-15),
    (1.1125369292536007e-308, -37.537836095576054, 1.431604367210731e-15),
    (2.2250738585072014e-308, -37.5193793471445, 6.931951822245301e-16),
    (4.450147717014403e-308, -37.500913527760254, 1.6715887933336322e-16),
    (4.831030593261088e-306, -37.375802387008456, -3.5169034489786056e-15),
    (9.332636185032189e-302, -37.11101193716479, -1.6677319755405472e-15),
    (1e-300, -37.0470962993612, 1.2855241155428752e-15),
    (4.5822446071278525e-300, -37.006015484607516, 2.0177136735253345e-15),
    (1.5777734535943326e-298, -36.910328647677325, -8.85120559802979e-17),
    (1e-295, -36.73524703977962, 1.0206504952689014e-15),
    (8.997777505160996e-292, -36.486743682062276, 1.4266340372380486e-15),
    (1e-288, -36.29416354159921, -4.3755253182670516e-16),
    (9.306106705354916e-287, -36.169139970927446, -1.0845539140715359e-15),
    (1.7382517102266018e-286, -36.15187479876783, 7.501440038911789e-16),
    (4.140821403431448e-285, -36.06413322326254, -3.519688268900171e-15),
    (1.9158329898490204e-282, -35.89369217355465, 1.7648888775497414e-15),
    (4.5506994393083704e-282, -35.86960024531205, -3.393494385009159e-15),
    (1e-281, -35.847661502376205, 1.5066453940615045e-16),
    (1.0405564979632074e-278, -35.65348032808697, -3.462712766287645e-15),
    (1.4776274103711042e-277, -35.57904296982743, -2.7980034202392066e-15),
    (1e-274, -35.3955362900749, 2.0242246782917595e-15),
    (2.648494447605817e-273, -35.302918692119775, 6.29975288253225e-16),
    (5.4039846504707666e-273, -35.28272835319779, 7.452209287749337e-16),
    (7.074529422068725e-273, -35.27509919420428, 1.3067054125144219e-15),
    (1.1830521861667747e-271, -35.19522149319814, 4.8176129636815295e-16),
    (2.1637957899023583e-270, -35.11261319551343, 1.9192737228726637e-15),
    (2.0115551771848495e-269, -35.04910785709158, -5.28410576799188e-16),
    (2.100970732571063e-268, -34.982161543840725, -1.5825162799531815e-15),
    (1e-267, -34.93757006331573, 3.009576075528822e-15),
    (3.8020413552479705e-266, -34.83336790615022, 2.0759715645111845e-15),
    (1e-260, -34.473530546165776, -3.3432671420194083e-15),
    (1e-253, -34.00316965285609, 7.315709846559584e-16),
    (5.834231727751548e-253, -33.951304966104104, -8.414702296646544e-16),
    (7.084398653343968e-252, -33.87775028027332, 1.028460409516433e-15),
    (3.4348783878879096e-250, -33.763089600720384, -1.6673052190706086e-16),
    (1e-246, -33.52622193933165, -1.0288169016467665e-16),
    (1.828087982763226e-241, -33.16318593475154, 3.082757213837228e-15),
    (1e-239, -33.042402854219326, 2.064713449684856e-15),
    (2.1043796711427236e-233, -32.59920675905058, -8.158472335439645e-16),
    (1e-232, -32.55140675651776, 2.6485444886208994e-15),
    (2.91607043610186e-231, -32.447724207325706, -2.617460602656476e-15),
    (1e-225, -32.05290466082274, -3.5357728963381508e-15),
    (1.6735949270973418e-223, -31.892920795933904, -1.1207063127398396e-15),
    (2.4370681667103995e-223, -31.8811463156228, -5.67096391380375e-16),
    (2.404803008451519e-222, -31.80933003386024, 4.955558020992862e-16),
    (3.132263421572525e-221, -31.728611737674807, -6.174449346240231e-16),
    (1.4061972836649803e-219, -31.608602626816328, 1.5203655953679163e-15),
    (1e-218, -31.54654166287722, 9.963624911262808e-16),
    (1.2315038709894176e-216, -31.39374411399111, 6.079010594622303e-16),
    (6.898842186858283e-216, -31.338864476209558, -4.188299249392127e-16),
    (1.90915054585281e-215, -31.306400552172306, -4.678205510348934e-16),
    (7.846090288330048e-215, -31.261268066363773, -3.1288187361080887e-16),
    (1.3025007855424203e-214, -31.24506687631096, 8.575744357453081e-17),
    (3.365836354785009e-214, -31.214697888097604, 1.5747376035473752e-17),
    (4.7860167935187616e-213, -31.129625713433324, 1.187214309164761e-15),
    (7.629879883687349e-212, -31.040640990577028, 1.1590972449653853e-15),
    (1e-211, -31.031933988253087, 1.5966504009747386e-15),
    (1.90109156629516e-211, -31.01124637272965, -7.716264798266136e-16),
    (9.407492130807395e-210, -30.88530713536191, 3.810177167884804e-16),
    (9.208058403065483e-208, -30.73669367124906, 9.742812055643159e-16),
    (6.487020083089855e-205, -30.522832658132632, -1.3098044576803064e-16),
    (1e-204, -30.50866559447339, 1.3122899604349715e-15),
    (8.794626950300816e-204, -30.43739578185044, -1.0982927481949794e-15),
    (1.5546603812178994e-202, -30.342984184371787, -1.6038062577992189e-15),
    (1.4573265460068097e-198, -30.04039474494798, 3.1865313307573577e-16),
    (1e-197, -29.976284241123036, -1.646868614852631e-15),
    (2.3293083439337234e-194, -29.716801857726434, 1.635739762247696e-15),
    (3.493999277728471e-193, -29.62563623592988, -1.4285739114613092e-15),
    (2.662548227300865e-192, -29.557085471325028, -7.667479710547373e-16),
    (1e-190, -29.43429692247552, -1.3289041149668065e-15),
    (2.1013762795313732e-188, -29.252259549710306, -1.0210336703339e-15),
    (2.2291770091055616e-187, -29.171509291849414, -8.450237996285923e-17),
    (1e-183, -28.88216453152746, -7.692751111583303e-16),
    (9.4861373068095e-179, -28.48309751185364, 3.394045943042276e-16),
    (1.2126313311318556e-178, -28.47448602987564, 3.486425309986451e-16),
    (2.4145558980647566e-178, -28.450318157809537, 2.375327658179702e-16),
    (6.831826708202765e-177, -28.332729177365003, -5.498544406156324e-16),
    (1e-176, -28.319295591228514, 1.393791608286e-17),
    (1.3244626000145296e-175, -28.22803143576287, 1.1742190021556847e-16),
    (1.036316996140405e-174, -28.155148970745515, 1.2671723926643862e-15),
    (3.1463164927404164e-173, -28.03381423596276, 5.647739584474107e-16),
    (3.753865368409945e-171, -27.862941151113606, 1.5139334826025459e-15),
    (1e-169, -27.745038845555097, -6.034765145710543e-16),
    (1.1215976728903007e-168, -27.657888167346652, -1.4865567607089186e-15),
    (3.7716425837453226e-164, -27.278931507672752, 3.229374649664709e-16),
    (1e-162, -27.15867444631008, 6.182228521336401e-16),
    (4.0829406163813955e-162, -27.106895233006252, -1.0426604316216598e-15),
    (1.298422265197285e-160, -26.97914354377125, 3.7493220755139676e-16),
    (7.394845222899238e-159, -26.829104953473358, -3.5190177426320474e-16),
    (4.1221642155932593e-156, -26.592702446363546, -1.526440360433844e-15),
    (1e-155, -26.55940339604333, -1.4867952583711094e-15),
    (3.054936363499605e-151, -26.16824984111858, -2.8460661959011485e-16),
    (1e-148, -25.946334805960586, -1.6940740792594767e-15),
    (4.206311067192491e-147, -25.80203612967804, -9.435176929581466e-16),
    (2.2546395375744592e-146, -25.736979700562323, -7.432774997553388e-16),
    (4.3454245738533924e-144, -25.532047657078166, -1.290346801282184e-15),
    (1e-141, -25.31847038944773, 5.838790048810676e-16),
    (2.939558614310992e-138, -25.001560477987645, -6.444843023944794e-16),
    (1e-134, -24.674685421075285, -7.134495817822919e-16),
    (2.2173398674464052e-132, -24.455162197035463, 7.526972304081701e-16),
    (2.036911955809673e-131, -24.36446062087248, 9.835232536009294e-16),
    (1.1664875526180907e-128, -24.102859240118047, -5.116533663846668e-16),
    (1e-127, -24.013705123838296, 4.246235862398214e-16),
    (1e-120, -23.334075067341868, -6.781374528551752e-16),
    (8.140264897178132e-119, -23.145117104071115, 1.2121168147761306e-15),
    (2.4701870316473436e-115, -22.796733143115173, 5.533592863226321e-16),
    (1.4543520950624716e-114, -22.718982048310842, 6.285658981299013e-16),
    (1e-113, -22.63412360930367, -9.844932251843276e-16),
    (3.0481081596817823e-112, -22.48294221158297, -1.4228373410724773e-15),
    (3.200318221713132e-112, -22.480778988370997, 1.063081101266002e-15),
    (6.876980507329246e-108, -22.033495350728945, 1.017948569875214e-15),
    (1e-106, -21.91191360011371, 6.429230815031559e-16),
    (2.2496317316599477e-105, -21.769662985763848, 1.5783342511883621e-15),
    (5.937208471787648e-104, -21.619110350490836, 5.273931721176656e-16),
    (1.0703213552967933e-101, -21.37801009665899, -1.7090980648232836e-15),
    (1e-99, -21.16517934393891, -1.7463458987893478e-15),
    (2.063373960325462e-99, -21.13100445676118, 1.236755192986432e-15),
    (3.0014186959498372e-96, -20.78430396223691, 2.4957670263445523e-16),
    (1.745610284298149e-95, -20.699618614757973, 2.357903567302125e-16),
    (1e-92, -20.391242913928913, -1.5110158436377943e-16),
    (9.14343545925351e-92, -20.282685721239755, 1.5140773932175777e-15),
    (4.909093465297727e-91, -20.19985664254582, -2.252981670429839e-16),
    (5.44531669556024e-91, -20.194736435439488, 1.2318559829486723e-15),
    (1.3167246931710777e-88, -19.921801305515256, -2.425047464906838e-16),
    (1e-85, -19.58690090625222, -1.0177590059692465e-16),
    (1e-78, -18.748267778305657, -3.582812302509174e-16),
    (1e-71, -17.870553523198097, -1.3142117349757275e-15),
    (3.884684644211291e-71, -17.794691768434717, -1.195545494152013e-15),
    (7.928109473175189e-71, -17.754683416100637, -4.717942722512306e-16),
    (1.8433594638742896e-69, -17.577146111628544, -1.1457268158065458e-15),
    (2.994582578483379e-69, -17.54960828483577, -1.1173103649550721e-15),
    (7.158713167138038e-67, -17.2357540120811, -3.5339249092432026e-16),
    (2.1150623365335907e-65, -17.03884369811387, -9.459248697000377e-16),
    (1e-64, -16.947738564553376, 1.4179269885894906e-15),
    (8.952908128990897e-64, -16.818356248204548, 1.4279351878703974e-15),
    (6.223015277861142e-61, -16.426074097022656, -1.411705533678893e-15),
    (1e-57, -15.97208109636667, 6.106012321114087e-16),
    (2.753020969735242e-54, -15.47028770392633, -7.484378239421327e-16),
    (1.4924250086405737e-52, -15.211100048772336, 1.6745551531244222e-17),
    (1.6940407852902883e-51, -15.05124296609427, -2.0112153207680681e-16),
    (1e-50, -14.933337534788489, -7.115972865468668e-17),
    (7.006492321624085e-46, -14.170185511544698, -6.61675358441416e-16),
    (6.45697504451086e-44, -13.848919790744823, 3.9669296778522913e-16),
    (1e-43, -13.817461164237983, -7.09890390632822e-16),
    (1.48713689372931e-41, -13.452551974959343, -2.6682635715154466e-16),
    (2.654120352980256e-38, -12.887281154755279, 1.2259226591215086e-16),
    (1e-36, -12.604276277268244, -1.2605635236267974e-16),
    (1.0034923960430567e-35, -12.421133151637148, -6.066068817795441e-16),
    (2.7608368747459656e-35, -12.339911214747806, 4.894816964824454e-16),
    (3.779150790757844e-31, -11.547971864554773, -2.32021960061917e-16),
    (7.888609052210118e-31, -11.484540434973038, 1.9614710830525101e-16),
    (1e-29, -11.262928484632365, -2.061883919751487e-16),
    (3.9696080566523204e-29, -11.140811998036183, 7.078245274599528e-16),
    (4.370946710133446e-28, -10.925126056115284, 2.796895763330304e-16),
    (8.271806125530277e-25, -10.21756993531259, 5.127129570769522e-16),
    (2.736238236937731e-24, -10.100922825443329, -5.45638584372106e-16),
    (1.44151131956122e-23, -9.936670579441783, 8.425082559635331e-16),
    (1e-22, -9.741789943090929, 7.419892564747165e-16),
    (4.938282253784624e-21, -9.33736035951726, 6.109443871506617e-16),
    (8.673617379884035e-19, -8.773321169027552, 4.203395252980565e-16),
    (8.743763798974206e-19, -8.772414511966927, 7.716437018100376e-16),
    (4.599992271507994e-18, -8.583536813375979, -8.600512911514944e-16),
    (5.551115123125783e-17, -8.292361075813595, -4.877575735510245e-16),
    (1.1102230246251565e-16, -8.209536151601387, 5.325239936691457e-16),
    (8.881784197001252e-16, -7.956038125481531, 3.689998694468376e-16),
    (1e-15, -7.941345326170997, 2.0527010523346465e-16),
    (9.094947017729282e-13, -7.047700256664409, -3.418585662809622e-17),
    (1.3887943864964021e-11, -6.657904643501103, -2.4703149369379486e-16),
    (7.03722880716319e-10, -6.05462565447353, -2.353807305799024e-16),
    (9.313225746154785e-10, -6.009353565530744, 6.373222048757356e-17),
    (1e-08, -5.612001244174789, 3.4397558614833114e-16),
    (1.2259509037545638e-08, -5.576653062032029, -1.5200379944491214e-16),
    (2.9802322387695312e-08, -5.419983174916868, -1.1434515992011049e-16),
    (5.960464477539063e-08, -5.294704084854598, 2.564146710100873e-16),
    (9.5367431640625e-07, -4.7630010342678135, -4.409786171168541e-16),
    (1.8223269440755143e-05, -4.128923653464738, -2.9416940250790243e-16),
    (3.0517578125e-05, -4.008772594168585, 3.9486151383856604e-17),
    (3.845889440910696e-05, -3.953805981882373, -1.6258661306205675e-16),
    (0.000244140625, -3.4871041041144313, 1.7315140718642634e-16),
    (0.0009765625, -3.0972690781987846, 1.463371683801674e-16),
    (0.001953125, -2.8856349124267573, 1.4514858800820624e-16),
    (0.00390625, -2.6600674686174597, 2.6436947435466783e-17),
    (0.004580178113601341, -2.606010840946419, 1.931418483642383e-16),
    (0.00618349149404172, -2.5014960274094307, 1.0473489361254217e-16),
    (0.0078125, -2.4175590162365053, 2.0303603038004557e-16),
    (0.013797334372222938, -2.203001133584668, 6.776490772913857e-17),
    (0.015037923258553909, -2.169090068962797, 1.9083464797339473e-16),
    (0.015625, -2.1538746940614564, 1.6110864551246e-16),
    (0.018750050631989423, -2.080277347857202, -1.286017185538277e-17),
    (0.02381337770760028, -1.9806837037605156, 6.284330731992058e-17),
    (0.025, -1.9599639845400543, 5.969747667120904e-17),
    (0.030492121994191268, -1.8736096718301478, 7.252667856454848e-18),
    (0.03125, -1.8627318674216515, 7.713594666652177e-17),
    (0.04137883671131537, -1.734904774080482, 1.3182161126151747e-17),
    (0.05906003605778021, -1.5627131834381887, -4.241058588124623e-17),
    (0.06042281140389527, -1.5512339755009248, 6.052427376495741e-17),
    (0.0617065316026173, -1.540604536340955, 6.196434055336455e-17),
    (0.0625, -1.5341205443525463, -1.1348835811852896e-17),
    (0.074999999, -1.4395314780028268, -5.1620839955128024e-17),
    (0.075, -1.439531470938456, -3.118675857973532e-17),
    (0.0750000001, -1.4395314702320188, -1.8680784247235222e-17),
    (0.08493030526342604, -1.3726518310200104, 4.041671975333448e-17),
    (0.09820134427510097, -1.2918684987448925, -1.3835935476895482e-17),
    (0.0992663284182328, -1.2857433211774032, -3.4162116767861175e-17),
    (0.1, -1.2815515655446004, -6.689417488119474e-17),
    (0.10827144225816832, -1.23577318644144, 9.795394329892551e-17),
    (0.116221773589949, -1.1940879989649833, -2.2393104599434802e-17),
    (0.125, -1.150349380376008, -8.78315312203147e-17),
    (0.15547892233981175, -1.013214230570535, 6.803048354094952e-17),
    (0.15645519517738515, -1.0091339658812513, 9.571748678921143e-17),
    (0.1721945078227547, -0.945528719700074, 5.545617470965428e-17),
    (0.1759275044026899, -0.9309972072432597, 4.145240481326719e-17),
    (0.20516247857345704, -0.8233219102278682, -4.115290395702401e-17),
    (0.20756432209557618, -0.8149015878831317, -4.7426816912532185e-17),
    (0.2135975647564129, -0.7940005184757026, 1.2693169262758119e-17),
    (0.2293170938053255, -0.7410977271584257, -3.047985086847774e-17),
    (0.2313858686175163, -0.7342904497215876, 3.869124106528423e-17),
    (0.23354331389194283, -0.7272274588019438, -3.354286427980973e-17),
    (0.23525993757036223, -0.7216334382194002, -2.0857821281876473e-17),
    (0.23971518216378862, -0.7072190460733522, -1.2176031649665167e-17),
    (0.24707390863522016, -0.6837266095944877, 7.58955395756652e-18),
    (0.2494328357205884, -0.6762756157590065, -6.2025411662796545e-18),
    (0.25, -0.6744897501960817, -3.7755511355050287e-17),
    (0.2633142571474607, -0.6331609947946887, -6.03258316201618e-18),
    (0.2699281808996389, -0.6130302142266151, 2.3244962732225033e-18),
    (0.2724197681027164, -0.6055109726337081, 1.3506977918409837e-17),
    (0.27300722418078127, -0.6037431091456288, -1.628641493585386e-17),
    (0.28661714144040384, -0.5632946172211823, -4.456187110577896e-17),
    (0.3187035918425277, -0.4713270752604928, -1.0938668015123703e-17),
    (0.33100399617013665, -0.43714252015337385, 2.2690571452344015e-17),
    (0.3331054952271838, -0.43135400175619704, 8.268162818069351e-18),
    (0.3480854676399734, -0.3904944813893106, -1.1434283516960422e-17),
    (0.3797888713600006, -0.3060353343188843, 7.379790580997183e-18),
    (0.3903552625657586, -0.2783932179263636, -1.9676600741031383e-17),
    (0.39393367564404136, -0.26908099988332335, -2.171000532333351e-17),
    (0.40520905477244984, -0.23988667701207086, 1.0036257288905716e-17),
    (0.4179941134606474, -0.2070276983511606, -6.8892153180943464e-18),
    (0.4198753274203939, -0.20221243163687577, -7.592184290389134e-18),
    (0.4324434404700387, -0.17015672862676523, -8.136436997670812e-18),
    (0.4361267118350673, -0.16079682793272715, -1.9731054744361873e-18),
    (0.441548502309837, -0.14704436255101386, -9.906462339027813e-18),
    (0.4638909369453993, -0.09063593945681125, -2.2532862559965947e-18),
    (0.4682583843748309, -0.07964856480635775, 6.242986729712294e-18),
    (0.4686615893658628, -0.07863470960919425, -4.975177933474228e-18),
    (0.4744468043904726, -0.06409622361836487, 1.8263378677935086e-19),
    (0.4788153245810677, -0.05312708757287241, 1.5849456114830845e-18),
    (0.4795205543219325, -0.05135692459308673, -2.5708282982976887e-18),
    (0.4842113373572885, -0.03958664515711784, -5.746126920791343e-22),
    (0.49025652527221275, -0.024425697816934155, -1.120192886328427e-18),
    (0.4924830301835166, -0.018843364148490544, 1.513309793980781e-18),
    (0.4999264148251412, -0.0001844506809405858, 7.64964031528702e-21),
    (0.5, 0.0, 0.0),
    (0.5020565556911267, 0.005155043475734687, -1.7583689276147548e-19),
    (0.5180887803645363, 0.04535739576196391, 5.646571648521482e-20),
    (0.5203506322853015, 0.05103361388521985, -4.142100638121965e-19),
    (0.5300812253617377, 0.07547404303454357, -3.8310643683210674e-18),
    (0.5353100013830728, 0.08862492689497828, 4.545386113388938e-18),
    (0.5549904800640159, 0.13828011574015492, -1.8272980564939603e-18),
    (0.5646915867853098, 0.16287503637245318, -8.829075910347545e-18),
    (0.5693407665688545, 0.17469605614457698, 3.040074415182784e-18),
    (0.5695809495470415, 0.17530739560848357, -5.5878345367935224e-18),
    (0.569615709149503, 0.1753958748968776, -2.4412452525002365e-18),
    (0.5711376031373121, 0.179271156496222, 9.719771801302095e-19),
    (0.5758631855184289, 0.19132161319752017, -9.33303294554823e-18),
    (0.5788225497630385, 0.1988821913577051, 5.039815357452599e-18),
    (0.5954543981375786, 0.241598604219759, -1.2872432304318032e-18),
    (0.6119977733312432, 0.28452973067257614, -1.9594600678202284e-18),
    (0.6185547481110594, 0.30168723024404315, 1.7024435599958396e-17),
    (0.6455712501003462, 0.3733909423665501, 2.5744466887748057e-17),
    (0.6586550407770793, 0.4087952603582051, 2.461325937429935e-17),
    (0.6621916365772088, 0.41845192794926567, -9.471404147412115e-18),
    (0.6690079315308818, 0.4371754163164327, 7.202028125952889e-19),
    (0.6823493713995702, 0.4742785896735573, -1.746230019727807e-17),
    (0.6844101070381475, 0.4800669529085907, -2.8762678697788185e-18),
    (0.6904849547452829, 0.49722542998440367, -1.2318453419520504e-17),
    (0.6924274095960966, 0.5027427049818634, 6.165924526724155e-18),
    (0.6971952139103545, 0.516350584817649, -5.250476582634295e-17),
    (0.7020793722950329, 0.5303904363986093, -2.2617532337031274e-17),
    (0.7081943329851277, 0.5481173413308856, -4.709329572285325e-17),
    (0.7359916197968754, 0.6310363449924974, 7.586454401001827e-18),
    (0.7377343223519427, 0.6363760377403271, 4.286090674209069e-17),
    (0.7411061755742271, 0.6467594366068112, 4.7360943943440364e-17),
    (0.75, 0.6744897501960817, 3.7755511355050287e-17),
    (0.7514143535658114, 0.6789472388489979, -6.274335947817188e-18),
    (0.7587486067764229, 0.7022828499081087, 4.4853422652356285e-17),
    (0.760544721421106, 0.7080558791934103, 2.931461269870055e-17),
    (0.777748925649365, 0.7646127935344382, -4.012283834171664e-17),
    (0.7785033205125594, 0.7671482806780634, -2.8293665319199025e-17),
    (0.794198161970503, 0.8210747771731935, 1.0386796453081948e-17),
    (0.7976159923774808, 0.8331360302355667, 2.8361237348030525e-18),
    (0.8217424752629586, 0.9220259318795546, -4.220095770976187e-18),
    (0.8249327140014989, 0.9343282970988243, -3.0477224895625023e-17),
    (0.8384962317332316, 0.9882963417350183, -3.4889614010418164e-17),
    (0.8400027100743793, 0.9944690215517825, 1.2960378645248453e-17),
    (0.8573423824815248, 1.0684551857415627, -9.902689592525594e-17),
    (0.8578370973942192, 1.0706522839286132, 5.032197940655477e-17),
    (0.8606746010896028, 1.0833551884134869, -8.083456746942528e-17),
    (0.8629291122195825, 1.0935741867826805, -4.566645605199796e-17),
    (0.8635739893438311, 1.0965182954481296, -5.641040983527331e-17),
    (0.8654141620136664, 1.1049721061559976, -1.3993803120591025e-17),
    (0.8654933562762951, 1.1053377011208243, 4.078495086301633e-17),
    (0.8772186128060422, 1.1611945899304688, 5.162537874466302e-17),
    (0.8794912681346712, 1.1724474369036113, 5.840611734201725e-17),
    (0.8851578957544572, 1.2011727216398074, -2.860901390710314e-17),
    (0.8870647315350112, 1.2110648880654433, -1.0431148465098193e-16),
    (0.8934976001769859, 1.2453454392688155, 1.0978174740273657e-16),
    (0.8939534862158537, 1.2478307978410963, -3.6559321462606286e-17),
    (0.8990756321844079, 1.2763021353830855, 6.94442364276269e-18),
    (0.9, 1.2815515655446006, 3.002501154998555e-18),
    (0.9014327482436929, 1.289758550484247, 8.258714538903774e-17),
    (0.904806513164539, 1.3094352023408187, 2.1509474782937664e-17),
    (0.9074712309069041, 1.325342622723005, 8.860169147987558e-17),
    (0.9248307082193088, 1.438336559013812, 5.715743576847713e-18),
    (0.9248382801310965, 1.4383899599645387, -6.43389264646071e-17),
    (0.925, 1.4395314709384561, 1.0325567278948469e-16),
    (0.9444994945455775, 1.5937099665607242, 1.275781711366568e-17),
    (0.9481329582636897, 1.6270141928873967, 3.2528845607981096e-17),
    (0.9535084762651644, 1.6798677616984972, -3.236093971704422e-18),
    (0.965242141552123, 1.8150533131166555, -4.9624258225591084e-17),
    (0.96875, 1.8627318674216515, -7.713594666652177e-17),
    (0.9764287434402413, 1.9850176024536015, -8.570427243065442e-17),
    (0.9863394516628233, 2.2068992810621135, 1.1209635064696147e-16),
    (0.99609375, 2.6600674686174597, -2.6436947435466783e-17),
    (0.99951171875, 3.2971933456919635, -1.9784958845831858e-16),
    (0.99993896484375, 3.841930685501911, 1.2650471274973467e-17),
    (0.9999923706054688, 4.324919040826046, 1.99983389699494e-16),
    (0.9999990463256836, 4.7630010342678135, 4.409786171168541e-16),
    (0.9999998807907104, 5.1665781197287535, -3.576654816017524e-16),
    (0.9999999850988388, 5.54259405780294, 2.0076697794110726e-16),
    (0.9999999981373549, 5.89595121673957, 3.5470103660818484e-16),
    (0.9999999997671694, 6.230260137989043, 3.950553986027692e-16),
    (0.9999999999708962, 6.548269367831731, 8.089590876475357e-18),
    (0.999999999996362, 6.8521276658960675, 5.441623406739185e-17),
    (0.9999999999995453, 7.143552034352189, 1.158472683229269e-16),
    (0.9999999999999432, 7.423939811985983, 5.6532612280773e-17),
    (0.9999999999999929, 7.694445998448803, -2.9302737896976223e-16),
    (0.9999999999999991, 7.956038125481531, -3.689998694468376e-16),
    (0.9999999999999999, 8.209536151601387, -5.325239936691457e-16),
];
/// (u as f32, Φ⁻¹(u) rounded to f64).
#[rustfmt::skip]
const QUANTILE_REFERENCE_FOR_F32_INPUTS: [(f32, f64); 250] = [
    (1.401298464324817e-45, -14.121426613350499),
    (1.0509738482436128e-43, -13.813881119103014),
    (1.1911036946760945e-43, -13.804864281759139),
    (1.317220556465328e-43, -13.797609623842026),
    (1.975830834697992e-43, -13.768344277193357),
    (7.174648137343064e-43, -13.674855035788477),
    (1.4657581936837587e-42, -13.622789791111764),
    (2.4452658202468058e-42, -13.58537016964348),
    (3.552291607063411e-42, -13.558001146450083),
    (7.041524783232206e-42, -13.507712040798008),
    (1.5651102548043882e-41, -13.448773302905638),
    (2.7794755039882747e-41, -13.406235820726152),
    (5.05420330112675e-41, -13.361804154799938),
    (3.3396165391328338e-40, -13.22052922879341),
    (4.050032821591586e-40, -13.20601482547903),
    (4.107233824905325e-40, -13.204958771828023),
    (7.346839692639297e-40, -13.161097029574297),
    (1.2178726992400915e-39, -13.122857462268977),
    (4.139266106501326e-39, -13.029836069696076),
    (5.877471754111438e-39, -13.003056530876323),
    (8.173127943814604e-39, -12.977822216159414),
    (1.1754943508222875e-38, -12.949952701187204),
    (4.80901642726568e-38, -12.841351711348695),
    (2.0931067363199846e-37, -12.726999142519212),
    (3.0754494699360537e-37, -12.696912251359864),
    (7.52316384526264e-37, -12.626696560491395),
    (1.1264261429997032e-35, -12.411885129598042),
    (1.5757757190246453e-35, -12.38498211526948),
    (1.9868885100269873e-35, -12.366370018356095),
    (3.8957567393633256e-35, -12.31215443929035),
    (6.114597318881732e-35, -12.275724643223372),
    (6.682968926519092e-35, -12.268529099067118),
    (7.100928914717789e-35, -12.263615720360294),
    (7.223845560578601e-35, -12.262225357493598),
    (1.7955160093322034e-33, -11.999117895935488),
    (1.7879169158987173e-31, -11.612132815846259),
    (7.888609052210118e-31, -11.484540434973038),
    (2.9085679900362156e-30, -11.371216167712982),
    (4.3472700080980154e-30, -11.336087435253384),
    (1.401389081411897e-29, -11.23315819468076),
    (2.8485397629352035e-29, -11.170326942271137),
    (9.914278093592308e-29, -11.059004699096164),
    (1.3243402076861196e-28, -11.033003737327636),
    (1.3489726109335893e-28, -11.031346669355326),
    (4.855691168458042e-28, -10.915574052619936),
    (5.567694950353365e-28, -10.903134469685531),
    (6.8957103138558615e-28, -10.883658500335686),
    (5.4644841720406586e-27, -10.693399906484442),
    (5.36892692377115e-26, -10.479439228912158),
    (8.424146999242032e-26, -10.436748511444343),
    (5.105767609651046e-25, -10.264246195242976),
    (8.271806125530277e-25, -10.21756993531259),
    (3.374927601682784e-24, -10.080330711977808),
    (1.407827046095109e-23, -9.93902644065671),
    (5.339244740452477e-23, -9.805341769938318),
    (1.485695821593837e-22, -9.701485948550856),
    (1.953561651415729e-22, -9.67351770579502),
    (6.554885327632064e-22, -9.5488865066056),
    (8.902700009898739e-20, -9.026004644968914),
    (2.7273936158887383e-19, -8.902611426680538),
    (5.269276469775975e-19, -8.82924407160859),
    (8.673617379884035e-19, -8.773321169027552),
    (1.0536985432291161e-18, -8.751390531935805),
    (3.525427640679059e-18, -8.614074958184212),
    (5.749136454224751e-18, -8.557859141791097),
    (7.629695594507413e-18, -8.525163659079798),
    (9.496729918184527e-18, -8.499789624896593),
    (1.2883555589014507e-17, -8.464311131234563),
    (8.476895963117694e-17, -8.241871271362),
    (2.157003943245456e-16, -8.129405536860485),
    (2.356250841683595e-16, -8.118688027591398),
    (2.3594518321308283e-16, -8.118523237706631),
    (6.634503720465449e-15, -7.703209957303392),
    (7.8209499694646e-15, -7.682167605060733),
    (1.3742539516027521e-14, -7.609644535718003),
    (2.3485513121930535e-14, -7.540072495606636),
    (2.6701026372560888e-14, -7.523321104806375),
    (2.9419855765953906e-13, -7.203144145076476),
    (3.2348448464163126e-13, -7.19019912446349),
    (9.094947017729282e-13, -7.047700256664409),
    (1.2866797471228208e-12, -6.9992502016726545),
    (4.751276629078038e-12, -6.813842812179941),
    (4.1360113250954456e-11, -6.495568884471047),
    (1.000000013351432e-10, -6.361340900353645),
    (1.9195081635281497e-10, -6.260436395050328),
    (2.994299808101175e-10, -6.190730572918094),
    (4.342514958732835e-10, -6.131873230962674),
    (9.313225746154785e-10, -6.009353565530744),
    (1.741670918598004e-09, -5.90702818084931),
    (2.070603688508754e-09, -5.8784520454019065),
    (1.6624440490886627e-08, -5.523406740466811),
    (2.9560329295463816e-08, -5.421440551439987),
    (2.9802322387695312e-08, -5.419983174916868),
    (4.0346577634409186e-08, -5.365571837214255),
    (5.960464477539063e-08, -5.294704084854598),
    (1.1920928955078125e-07, -5.1665781197287535),
    (1.5180813761617173e-07, -5.121188300888129),
    (2.2367578367266105e-07, -5.047618387278653),
    (9.5367431640625e-07, -4.7630010342678135),
    (2.0840898287133314e-06, -4.602815243915793),
    (2.4213936740125064e-06, -4.571485530556277),
    (3.152105364279123e-06, -4.515921194442389),
    (1.52587890625e-05, -4.169569323349106),
    (2.9609413104481064e-05, -4.015902141008314),
    (3.4395729016978294e-05, -3.980427449573575),
    (7.853413262637332e-05, -3.779619393562278),
    (0.0001220703125, -3.668329285121323),
    (0.0001466582325519994, -3.6211322987036487),
    (0.00020675428095273674, -3.5313088833222745),
    (0.0002861330867744982, -3.4444293488904076),
    (0.0007345455233007669, -3.1807208690573034),
    (0.0009765625, -3.0972690781987846),
    (0.0012237951159477234, -3.0297465709533764),
    (0.0027504877652972937, -2.776132675934304),
    (0.003094366518780589, -2.7376104726776975),
    (0.0036981767043471336, -2.6784510868569282),
    (0.00390625, -2.6600674686174597),
    (0.00801632460206747, -2.4081714627857247),
    (0.017949465662240982, -2.0980703497753326),
    (0.02500000037252903, -1.9599639781660516),
    (0.03125, -1.8627318674216515),
    (0.06530236452817917, -1.5117214908678478),
    (0.06870055198669434, -1.4855389860420336),
    (0.07460399717092514, -1.4423346335607543),
    (0.07500000298023224, -1.4395314498849905),
    (0.10848109424114227, -1.2346462490481354),
    (0.125, -1.150349380376008),
    (0.13172413408756256, -1.1182780275706716),
    (0.13204479217529297, -1.1167772360595745),
    (0.13590477406978607, -1.0989049022809472),
    (0.13902926445007324, -1.0846910145008088),
    (0.14248475432395935, -1.0692223087480586),
    (0.14936065673828125, -1.0391793907852653),
    (0.15506593883037567, -1.01494535269659),
    (0.160856693983078, -0.990943053254886),
    (0.1660241186618805, -0.9699964987959384),
    (0.16940927505493164, -0.9565022461544772),
    (0.1849776655435562, -0.8965570388895711),
    (0.19596271216869354, -0.8561308172611696),
    (0.20926986634731293, -0.8089572568526342),
    (0.24006883800029755, -0.7060811458129137),
    (0.2439095824956894, -0.693781629358564),
    (0.25, -0.6744897501960817),
    (0.25094741582870483, -0.6715113496575112),
    (0.2566078305244446, -0.6538388079476445),
    (0.2771669328212738, -0.5912784509527317),
    (0.2832711637020111, -0.5731511933388805),
    (0.31982308626174927, -0.4681935664463694),
    (0.3215762972831726, -0.46329546696257545),
    (0.3334468603134155, -0.43041508967210645),
    (0.3534555733203888, -0.37600773358485234),
    (0.35853123664855957, -0.36238750787920854),
    (0.3610369861125946, -0.35568834780859265),
    (0.3668438196182251, -0.340224274187603),
    (0.3678862750530243, -0.3374568300480781),
    (0.3739420473575592, -0.32143060298576637),
    (0.37954002618789673, -0.30668906688832986),
    (0.3888879120349884, -0.28221869515157466),
    (0.389844685792923, -0.2797238594440789),
    (0.4026893377304077, -0.24639215891368021),
    (0.4088134169578552, -0.23059837015828052),
    (0.42271333932876587, -0.19495691314243763),
    (0.42839714884757996, -0.1804563777004957),
    (0.4333290457725525, -0.1679049046665287),
    (0.43641355633735657, -0.16006850237725181),
    (0.46060580015182495, -0.09890764315801137),
    (0.46974456310272217, -0.07591197936670155),
    (0.4818700850009918, -0.045460611359131216),
    (0.4819697439670563, -0.04521054652735838),
    (0.48904573917388916, -0.027461711212019888),
    (0.495530366897583, -0.01120394310939713),
    (0.5, 0.0),
    (0.5011703372001648, 0.002933604524564241),
    (0.5199313163757324, 0.049981203228720274),
    (0.5596113204956055, 0.14998384739980294),
    (0.5605863928794861, 0.1524560981021637),
    (0.5796172618865967, 0.2009144402896895),
    (0.5854390263557434, 0.21582783902690095),
    (0.5867899060249329, 0.219295088056462),
    (0.6248679757118225, 0.31829121358369517),
    (0.6318924427032471, 0.3368697171745735),
    (0.6360190510749817, 0.3478379358717335),
    (0.6421160101890564, 0.36412056651215363),
    (0.6568955779075623, 0.40400526954416854),
    (0.658822774887085, 0.409252390823644),
    (0.6589904427528381, 0.40970942623785267),
    (0.6591286659240723, 0.41008626455246133),
    (0.6600381135940552, 0.4125671505579034),
    (0.664699375629425, 0.42532297313184325),
    (0.6686473488807678, 0.43618115136288493),
    (0.6728934049606323, 0.44791687375410083),
    (0.6769800782203674, 0.45927061934905444),
    (0.6812094449996948, 0.47108349650997366),
    (0.6885190606117249, 0.4916569466482567),
    (0.6914541125297546, 0.4999762865180686),
    (0.7086746692657471, 0.5495170581076619),
    (0.7122041583061218, 0.5598354465553983),
    (0.720399022102356, 0.584027283907967),
    (0.7302072048187256, 0.6134397789705487),
    (0.7315788865089417, 0.6175951734305399),
    (0.75, 0.6744897501960817),
    (0.7522547841072083, 0.6816023449539149),
    (0.7561197876930237, 0.6938752843445133),
    (0.7674473524093628, 0.7304661524080082),
    (0.7716310024261475, 0.7442289194329573),
    (0.7923488616943359, 0.8145983126869202),
    (0.7986822128295898, 0.8369234923679746),
    (0.8027649521827698, 0.8515388430882905),
    (0.804381251335144, 0.8573753146412746),
    (0.8113047480583191, 0.8827145775904355),
    (0.8138542771339417, 0.8921893572038793),
    (0.8203984498977661, 0.916884627467304),
    (0.8479240536689758, 1.0275705299894793),
    (0.8528755307197571, 1.0488461382265142),
    (0.8689809441566467, 1.1215869291912919),
    (0.875, 1.150349380376008),
    (0.8872023224830627, 1.211783267442681),
    (0.9219925999641418, 1.4186029681006045),
    (0.925000011920929, 1.439531555152324),
    (0.9305375218391418, 1.4798062647556811),
    (0.9313156604766846, 1.4856614997424802),
    (0.9375, 1.5341205443525463),
    (0.9425574541091919, 1.5766108625278377),
    (0.9520487785339355, 1.6650516939931093),
    (0.9671960473060608, 1.8410931769156305),
    (0.9680330753326416, 1.8526408773577128),
    (0.96875, 1.8627318674216515),
    (0.9799060821533203, 2.051813038293812),
    (0.984375, 2.1538746940614564),
    (0.985655665397644, 2.187738317951761),
    (0.9921875, 2.4175590162365053),
    (0.9952061176300049, 2.590352686564245),
    (0.99609375, 2.6600674686174597),
    (0.998046875, 2.8856349124267573),
    (0.9987950921058655, 3.0344413839062034),
    (0.9990234375, 3.0972690781987846),
    (0.99951171875, 3.2971933456919635),
    (0.999755859375, 3.4871041041144313),
    (0.9998779296875, 3.668329285121323),
    (0.99993896484375, 3.841930685501911),
    (0.999969482421875, 4.008772594168585),
    (0.9999847412109375, 4.169569323349106),
    (0.9999923706054688, 4.324919040826046),
    (0.9999961853027344, 4.4753284246542036),
    (0.9999980926513672, 4.621231001499247),
    (0.9999990463256836, 4.7630010342678135),
    (0.9999995231628418, 4.900964207963193),
    (0.9999997615814209, 5.035405969463927),
    (0.9999998807907104, 5.1665781197287535),
    (0.9999999403953552, 5.294704084854598),
];
/// (x, Φ(x) as a double-double hi + lo).
#[rustfmt::skip]
const CDF_F64: [(f64, f64, f64); 92] = [
    (-38.4, 6.4e-323, 0.0),
    (-38.026636475236536, 1.0475277e-316, -0.0),
    (-38.0, 2.88542835e-316, 0.0),
    (-37.88420949715207, 2.341720966e-314, 0.0),
    (-37.5, 4.605353009581955e-308, -5e-324),
    (-37.418227350104615, 9.874395602800466e-307, -7.4e-323),
    (-36.92149143429893, 1.044593983983431e-298, -9.896291006e-315),
    (-35.259816930778875, 1.2132649733969382e-272, -6.310187233497857e-289),
    (-35.24478562971004, 2.0619017020313232e-272, -7.274975557134458e-290),
    (-35.0, 1.1249107064724062e-268, 1.986948300234996e-286),
    (-34.58664987932939, 2.0054709326295964e-262, -2.1359235239473067e-279),
    (-32.17988995665561, 1.686935701582126e-227, -5.801934803457536e-245),
    (-31.388430118543305, 1.4553073532257646e-216, 4.342635210728407e-233),
    (-31.369716574709567, 2.6196112978065015e-216, 3.330391574044447e-233),
    (-30.0, 4.906713927148187e-198, -1.177867140585931e-214),
    (-28.140707914961716, 1.5568594783982698e-174, 1.5980082606806966e-191),
    (-26.905310234191546, 9.517351414413035e-160, 4.346727541531073e-177),
    (-26.541543666275018, 1.607781146037073e-155, -6.871854688697794e-172),
    (-24.432134943157294, 3.8966501505791226e-132, 2.1068564599021158e-148),
    (-24.425223008586972, 4.6147084062158033e-132, -2.671192930204711e-148),
    (-24.32722318667056, 5.050746233366843e-131, 8.520041635394395e-148),
    (-24.15279466683024, 3.489248311972172e-129, -2.2611156747115683e-145),
    (-23.940489740572815, 5.803930750709745e-127, 3.3024691466205776e-144),
    (-21.168387272917652, 9.342114978253108e-100, -5.243938834388883e-116),
    (-21.128041966510704, 2.196967673501083e-99, -1.8377524742664095e-115),
    (-20.881183343106347, 3.9700460685691087e-97, 2.3435474428287803e-113),
    (-20.292329651529016, 7.515080951596039e-92, -2.6914833308696966e-109),
    (-20.0, 2.7536241186062337e-89, -4.205855543202273e-106),
    (-19.540242952766558, 2.4971969121609438e-85, -1.0837803358545557e-101),
    (-18.48904166550208, 1.2650545599112195e-76, 3.0077187821111273e-93),
    (-15.359208402968935, 1.5365195766553054e-53, 6.642872715549201e-70),
    (-15.143758349482471, 4.1656630162099454e-52, 2.19521195314677e-68),
    (-14.335476084105828, 6.567137399446502e-47, -7.518525981919265e-65),
    (-14.284346402688058, 1.3698388351883816e-46, 6.157259024829777e-63),
    (-13.735923131176033, 3.093125784570903e-43, 8.317219494991053e-60),
    (-13.099148458521213, 1.6648621756920848e-39, -1.3359894768619123e-55),
    (-13.012661818079248, 5.1833550074761116e-39, 2.6417466038331345e-55),
    (-10.207211893750546, 9.20391496619652e-25, 7.433503976391502e-41),
    (-10.0, 7.619853024160525e-24, 6.1543366579282245e-40),
    (-9.904758146725857, 1.9846462678893332e-23, -8.98727726129564e-41),
    (-9.8388954831487, 3.8273280480669e-23, -6.091834691728171e-40),
    (-9.565809204488527, 5.566356260310976e-22, 1.3525160511654544e-38),
    (-8.773682377665885, 8.645826374495449e-19, 3.259495803442956e-35),
    (-8.0, 6.220960574271784e-16, 2.491586890683703e-32),
    (-7.64131486271701, 1.0750726639283503e-14, -6.358288221127471e-32),
    (-7.159436726555313, 4.0504612189457073e-13, -1.4741525634126763e-29),
    (-5.66, 7.568649751997714e-09, -9.186360509158747e-26),
    (-5.656, 7.747073323749068e-09, -7.317053485866609e-25),
    (-5.306824337024423, 5.577579262711418e-08, 1.0681008032136659e-24),
    (-5.0, 2.866515718791939e-07, -1.8004269120872359e-25),
    (-3.5712926412958694, 0.00017761186173668298, 1.0167002941206785e-21),
    (-3.223489251060329, 0.0006331952564564886, 3.672029980096857e-20),
    (-3.0, 0.0013498980316300946, -5.053886685858262e-20),
    (-2.810031142178211, 0.0024768353232429634, -1.4026017773907918e-19),
    (-2.5454780954126335, 0.005456410515741943, 1.9311854678497465e-19),
    (-2.0, 0.02275013194817921, -1.3849763108389696e-18),
    (-1.612828065783468, 0.05339093341135416, 2.0387262085350292e-18),
    (-1.0, 0.15865525393145705, 4.9468552901786335e-18),
    (-0.8647358155755498, 0.19359190339070587, 2.10781494879945e-18),
    (-0.675, 0.249837882471777, 7.560760323633863e-18),
    (-0.67448975, 0.25000000006231016, 2.7602382511340317e-17),
    (-0.6744, 0.2500285213729406, -1.1707065809240466e-17),
    (-0.5, 0.3085375387259869, 1.4568778275699303e-17),
    (-0.1, 0.460172162722971, 4.236746516162269e-18),
    (-1e-05, 0.49999601057719606, -7.291233484342103e-18),
    (-1e-300, 0.5, 0.0),
    (0.0, 0.5, 0.0),
    (1e-10, 0.5000000000398942, 2.898477520670205e-17),
    (0.3, 0.6179114221889527, -4.172211963776293e-17),
    (0.6454415061745706, 0.7406794434614021, -4.5506777788755675e-17),
    (0.67449, 0.7500000793818263, -2.452157538421182e-17),
    (0.751579632727335, 0.7738480523012216, -5.1476307066079546e-17),
    (1.0, 0.8413447460685429, 2.280872032545028e-17),
    (1.1826284472243316, 0.8815217833992892, -1.2380818666729688e-17),
    (1.291501969986399, 0.9017351637775556, -2.2507029331095398e-17),
    (2.0, 0.9772498680518208, 1.3849763108389696e-18),
    (2.575345588011544, 0.9949930012386914, -3.2543116809316446e-17),
    (3.032824733885839, 0.9987886186571996, 3.435498572162841e-17),
    (3.429251818127703, 0.999697376156692, 5.5057317806218766e-17),
    (3.5953931495591718, 0.9998380489739104, -3.933715563893785e-17),
    (4.0, 0.9999683287581669, 5.72832992261269e-20),
    (4.077410624831359, 0.9999772299869203, -1.0103969013103225e-18),
    (5.1752341034603475, 0.9999998861873055, 5.1823730445092775e-18),
    (5.7, 0.9999999940096286, 2.0063821361555713e-17),
    (6.042040541026921, 0.999999999239114, -4.783948359678482e-17),
    (6.102351373059825, 0.9999999994774036, -2.3163207206978645e-17),
    (6.705369888931251, 0.9999999999899551, 1.2500292203523465e-17),
    (6.848319365441185, 0.9999999999962639, -7.78849161250877e-18),
    (7.0, 0.9999999999987201, 5.255890204545542e-17),
    (7.698392520811211, 0.9999999999999931, -6.045185458178102e-18),
    (8.0, 0.9999999999999993, 4.403775734791551e-17),
    (8.3, 1.0, -5.205569744890254e-17),
];
/// (u, ln(u/(1 − u)) as a double-double), mpmath at 60 digits.
#[rustfmt::skip]
const LOGIT_F64: [(f64, f64, f64); 73] = [
    (5e-324, -744.4400719213812, -4.422444340918698e-14),
    (8.218e-320, -734.7209279685907, -5.517407195204725e-14),
    (8.0936727790997e-310, -711.7102962101061, 1.3269160331564084e-14),
    (2.2250738585072014e-308, -708.3964185322641, -2.7475416721234714e-14),
    (1e-300, -690.7755278982137, -2.3670096176709832e-14),
    (3.503788498995741e-278, -638.8648110409679, -5.110471067196139e-14),
    (1.5491266002868413e-277, -637.378379470922, 2.401238691549211e-14),
    (3.9913856654263615e-274, -629.524177025188, -5.2752615231022806e-14),
    (2.3779695141742865e-228, -524.1231542243995, -1.8075043414096704e-14),
    (1.8008084038556777e-226, -519.7959953393203, 3.404304780428652e-14),
    (5.722979153167986e-224, -514.0345713298865, 1.1341066795807178e-14),
    (7.250335161910269e-224, -513.7980131336392, 2.783433283669152e-15),
    (8.014054192615674e-193, -442.3177261734167, 7.707720076877643e-15),
    (2.3163076413380175e-187, -429.7434380059498, 7.75896352276689e-15),
    (9.984819792108474e-180, -412.16425082008425, -4.7268917197610574e-15),
    (2.6557764838854845e-177, -406.5808243870367, -1.3019336393195217e-14),
    (1.7329390874061728e-176, -404.70515750547673, 2.6688301535391844e-14),
    (3.640515294335765e-175, -401.6602660379507, 1.2486756976902576e-14),
    (1.4012450680812168e-170, -391.1021046332463, 4.911026054802471e-15),
    (7.789886057399924e-169, -387.08405448299595, -1.3591950242678307e-14),
    (2.891643283439765e-165, -378.8647153933039, -2.0180444057104096e-14),
    (8.880532115331258e-163, -373.13750867992303, 2.1584879871596845e-14),
    (5.570192884922008e-155, -355.18325973148757, 1.1749447202703036e-14),
    (7.319659732824792e-150, -343.3972001068008, -2.7440444094281828e-14),
    (6.320636529830527e-119, -272.1638061464589, -1.4631689113986332e-14),
    (1.3682864161508864e-111, -255.2733861565219, -2.0429628876937266e-16),
    (1.877467437774741e-108, -248.04926628224678, -1.3718066449014373e-14),
    (3.685842943021066e-98, -224.34883986413223, -4.493588402839834e-15),
    (1.463569832929985e-69, -158.49749287419237, 2.873130520639324e-15),
    (4.153318153015381e-55, -125.21827254496021, 2.9679159416611126e-16),
    (2.0514707916084905e-35, -79.87192125957097, -9.159964963108527e-16),
    (1.063131782563159e-17, -39.08272751691513, 3.9887772187307167e-17),
    (3.5724811525854386e-15, -33.26551603979608, 7.619423623828831e-16),
    (1e-10, -23.025850929840455, -1.3537942951990192e-15),
    (0.010128373627344978, -4.582234509133037, -3.4186608538114104e-16),
    (0.022754274070887592, -3.7599851320947315, 1.353404347623615e-16),
    (0.02736935365743165, -3.57058049940877, 2.036552157300409e-16),
    (0.06573195132803966, -2.654178258209786, -1.3743067613863887e-16),
    (0.1, -2.197224577336219, -2.009842082264122e-16),
    (0.22433551238962557, -1.2405773109565308, -3.935533605839884e-18),
    (0.23226156770830275, -1.1955849085888306, -1.8153014992119436e-17),
    (0.23480038709853956, -1.1814009951035624, -3.092131786593324e-17),
    (0.25, -1.0986122886681098, 9.07129723500153e-17),
    (0.25350600496212594, -1.080000061827139, 6.738507275149444e-18),
    (0.25823504790873264, -1.0551622082419452, 1.0999310919990544e-16),
    (0.2588553818900783, -1.0519262377223253, 1.0824565595750241e-16),
    (0.2930219961610101, -0.8807518750239365, 4.5039364077078203e-17),
    (0.30423808333581615, -0.8271969642981631, 4.74260059087164e-17),
    (0.335063350697719, -0.6853721514038053, 9.529667755983796e-18),
    (0.3477805442682862, -0.6288094329076287, -5.371168831520736e-17),
    (0.36152277491407514, -0.5687609646732524, 2.6472863798457076e-17),
    (0.36924891943504434, -0.5354403056331785, 2.6849656664231097e-17),
    (0.40951572994989616, -0.3659676817940222, 1.0013137120604163e-17),
    (0.4169526266056648, -0.3352958309324722, 1.9008305992504753e-17),
    (0.49999999999999994, -2.220446049250313e-16, -9.123036877114697e-49),
    (0.5, 0.0, 0.0),
    (0.5000000000000001, 4.440892098500626e-16, 7.29842950169175e-48),
    (0.6130273124438053, 0.4600553745678355, -1.464551153111263e-17),
    (0.6267487533654431, 0.5182939716315107, -6.3041544915519435e-18),
    (0.6430223522504103, 0.5885063176019575, -4.39485197797922e-17),
    (0.7278824586405982, 0.983905466947403, -3.806518142219868e-17),
    (0.7434142500319177, 1.0637905097966245, 8.351623152147144e-17),
    (0.75, 1.0986122886681098, -9.07129723500153e-17),
    (0.7892419935789009, 1.3203623967496319, 1.0817398053579921e-16),
    (0.7903311998112629, 1.326922954110344, 1.888111151372911e-17),
    (0.7957382807354629, 1.359868229579929, 6.267000686904086e-17),
    (0.8076368242952832, 1.434727357147687, 1.391034837591616e-17),
    (0.8424283777497127, 1.676408547692751, -9.244463022656207e-17),
    (0.9, 2.1972245773362196, 6.529028299444866e-17),
    (0.9187654021373827, 2.4256895761453046, -6.086877135381522e-17),
    (0.973884374526181, 3.618758772259484, -1.6825325280767533e-16),
    (0.9999999403953552, 16.63553227383404, -3.3160725496309544e-16),
    (0.9999999999999999, 36.7368005696771, 5.629609965634449e-16),
];
/// TrimmedLogistic(0.3, −π, π): (u, x(u)), mpmath at 60 digits.
#[rustfmt::skip]
const TRIMMED_F64: [(f64, f64); 25] = [
    (0.0, -3.141592653589793),
    (1e-10, -3.141591594234436),
    (0.00913893725212156, -1.4048894339476197),
    (0.09312785075413221, -0.6827266107021724),
    (0.1009043209819156, -0.6560902748233082),
    (0.11360040111754766, -0.6162790537277595),
    (0.12151484372565957, -0.593388537569053),
    (0.15317994281459368, -0.5129170431327938),
    (0.22781104087812964, -0.3661875412228727),
    (0.31937455741671295, -0.22698015226245594),
    (0.4000109330103857, -0.12161878752262015),
    (0.5, -2.333630729197928e-62),
    (0.5111224179603767, 0.01334834740466105),
    (0.6255810264244387, 0.1539825222805208),
    (0.6554031880943525, 0.19285096734222537),
    (0.6593662846845885, 0.19812937848118892),
    (0.6868002939836768, 0.23554600446981622),
    (0.765382702594133, 0.35470098284275514),
    (0.7828228375365307, 0.38462962696535596),
    (0.8169883494890666, 0.44878648543432215),
    (0.9187536674977407, 0.7275644031604046),
    (0.9405770364907561, 0.8284099361436058),
    (0.9527660147386598, 0.901105807818633),
    (0.999, 2.0636570576561954),
    (0.9999999999999999, 3.141592653588617),
];
