//! The invariants every continuous 1D sampler keeps, run on the catalogue's one list of them
//! (each entry's [`Continuous1D::checked`] parameter sets), in f32 and f64: edge inputs and a
//! dense grid of `u` (finite, in the support, pdf > 0, `sample_with_pdf` consistent, invert in
//! `[0, 1)`, the stated round-trip bound, cdf in `[0, 1]`, monotone), the pdf integrating to 1,
//! the cdf as the integral of the pdf, the edges of pdf, cdf and invert, and inverses that are
//! never NaN. The checks themselves are mc-inversion's `tests/common` (shared with that crate's
//! per-sampler tests). The ignored tests print the accuracy and monotonicity tables of the
//! mc-inversion docs: `cargo test -p xtask --release -- --ignored --nocapture print_`.

#[path = "../../../crates/mc-inversion/tests/common/mod.rs"]
mod common;

use super::{Continuous1D, ENTRIES, continuous_1d, references::widened};
use crate::registry::{CliFloat, build};
use crate::suite::{Sizes, describe, params};
use common::{Case, check_point, integrate_pdf, roundtrip_errors, uniform_grid};
use mc_core::Float;
use mc_core::ulp::{ulp_distance, ulps_from_reference, within_ulps};

/// Every checked parameter set of every continuous 1D entry, in precision `F` (the f64 cases
/// read their parameters through f32, so that the f64 case is the f32 one's reference).
fn cases<F: CliFloat>() -> Vec<Case<F>> {
    let mut out = Vec::new();
    for (entry, continuous) in continuous_1d() {
        for pairs in continuous.checked {
            let given = params(pairs);
            let given = if F::MANTISSA_DIGITS == 24 {
                given
            } else {
                widened(&given).unwrap_or_else(|e| panic!("{}: {e}", entry.name))
            };
            let sampler = build::<F>(entry.name, &given)
                .unwrap_or_else(|e| panic!("{}: {e}", entry.name))
                .continuous
                .unwrap_or_else(|| panic!("{} builds no continuous sampler", entry.name));
            out.push(Case {
                name: format!("{} {}", entry.name, describe(pairs)),
                sampler,
                roundtrip_eps: continuous.round_trip_bound,
            });
        }
    }
    out
}

/// The entries that build a typed 1D sampler are exactly those with a [`Continuous1D`], and
/// each checks at least one parameter set: none can be left out of the checks below.
#[test]
fn every_continuous_sampler_is_checked() {
    let sizes = Sizes::new(true, None);
    for entry in ENTRIES {
        for case in <f64 as CliFloat>::cases(entry)(sizes) {
            let pairs: Vec<(&str, &str)> = case
                .params
                .split(' ')
                .filter(|p| *p != "-")
                .filter_map(|p| p.split_once('='))
                .collect();
            let built = build::<f64>(entry.name, &params(&pairs))
                .unwrap_or_else(|e| panic!("{}: {e}", entry.name));
            assert_eq!(
                built.continuous.is_some(),
                entry.continuous.is_some(),
                "{}: a 1D sampler needs `continuous:` in its entry, and only a 1D sampler has one",
                entry.name
            );
        }
        if let Some(Continuous1D { checked, .. }) = &entry.continuous {
            assert!(!checked.is_empty(), "{}: no checked parameters", entry.name);
        }
    }
    assert_eq!(continuous_1d().count(), 12);
}

fn grid_invariants<F: CliFloat>() {
    let us = uniform_grid::<F>();
    for case in cases::<F>() {
        let mut previous = F::neg_infinity();
        for &u in &us {
            check_point(&case, u);
            let x = case.sampler.sample(u);
            assert!(
                x >= previous,
                "{} [{}]: not monotone at u = {u:e}: {x:e} < {previous:e}",
                case.name,
                F::NAME
            );
            previous = x;
        }
    }
}

#[test]
fn grid_invariants_f32() {
    grid_invariants::<f32>();
}

#[test]
fn grid_invariants_f64() {
    grid_invariants::<f64>();
}

/// The midpoint rule of [`integrate_pdf`] from `lower` (the support's start, or the smallest
/// sample where the support is unbounded below).
fn integrate_from<F: CliFloat>(case: &Case<F>, lower: f64, upper: f64) -> f64 {
    let s = case.sampler.as_ref();
    let n = 200_000;
    let h = (upper - lower) / n as f64;
    (0..n)
        .map(|k| s.pdf(F::from_f64(lower + (k as f64 + 0.5) * h)).into_f64() * h)
        .sum()
}

fn pdf_integrates_to_one<F: CliFloat>() {
    // The midpoint rule is O(h) across the tables' jumps.
    let tolerance = if F::MANTISSA_DIGITS == 24 { 2e-4 } else { 1e-4 };
    for case in cases::<F>() {
        let s = case.sampler.as_ref();
        let (lo, _) = s.support();
        let zero = s.invert(F::ZERO); // exercises invert at the edge
        assert!(zero == F::ZERO || zero.is_finite());
        let integral = if lo.is_finite() && s.pdf(lo) == F::infinity() {
            // An integrable singularity at the start (the power law below a = 1), which the
            // midpoint rule resolves only as O(h^a): from the median, starting at its cdf.
            let start = s.sample(F::HALF);
            let (_, hi) = s.support();
            s.cdf(start).into_f64() + integrate_from(&case, start.into_f64(), hi.into_f64())
        } else if lo.is_finite() && s.pdf(lo) > F::ZERO {
            // 60 means past the start covers all but e⁻⁶⁰ of an exponential.
            let upper = lo.into_f64() + 60.0 / s.pdf(lo).into_f64();
            integrate_pdf(s, upper)
        } else {
            // A density that starts at 0 or has no start (the normal family): from the
            // smallest to the largest sample, beyond which lies less than 2⁻²⁴ of the mass.
            // (A density that is 0 at the start may keep its samples far from it: the power
            // law of a = 10³ starts at 0.895 in f32.)
            let lower = if lo.is_finite() && s.pdf(lo) > F::ZERO {
                lo.into_f64()
            } else {
                s.sample(F::ZERO).into_f64()
            };
            let (_, hi) = s.support();
            let upper = if hi.is_finite() {
                hi.into_f64()
            } else {
                s.sample(F::ONE_MINUS_EPSILON).into_f64()
            };
            integrate_from(&case, lower, upper)
        };
        assert!(
            (integral - 1.0).abs() <= tolerance,
            "{} [{}]: ∫pdf = {integral}",
            case.name,
            F::NAME
        );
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

fn cdf_is_integral_of_pdf<F: CliFloat>() {
    for case in cases::<F>() {
        let s = case.sampler.as_ref();
        let (lo, hi) = s.support();
        let hi = if hi.is_finite() {
            hi
        } else {
            s.sample(F::from_f64(0.9))
        };
        // Unbounded below: from the 10% quantile, the integral starting at its cdf. An
        // integrable singularity at the start (the power law below a = 1): from the median.
        // A density of 0 at the start: from the smallest sample (the power law of a = 10³
        // starts at 0.895 in f32).
        let (start, mut integral) = if lo.is_finite() && s.pdf(lo) == F::infinity() {
            let start = s.sample(F::HALF);
            (start, s.cdf(start).into_f64())
        } else if lo.is_finite() && s.pdf(lo) == F::ZERO {
            let start = s.sample(F::ZERO);
            (start, s.cdf(start).into_f64())
        } else if lo.is_finite() {
            (lo, 0.0)
        } else {
            let start = s.sample(F::from_f64(0.1));
            (start, s.cdf(start).into_f64())
        };
        let (lo64, hi64) = (start.into_f64(), hi.into_f64());
        let n = 20_000;
        let h = (hi64 - lo64) / n as f64;
        for k in 0..n {
            integral += s.pdf(F::from_f64(lo64 + (k as f64 + 0.5) * h)).into_f64() * h;
            if k % 997 == 0 {
                let x = F::from_f64(lo64 + (k as f64 + 1.0) * h);
                let c = s.cdf(x).into_f64();
                let tolerance = if F::MANTISSA_DIGITS == 24 { 1e-3 } else { 2e-4 };
                assert!(
                    (c - integral).abs() <= tolerance,
                    "{} [{}]: cdf({x:e}) = {c} vs ∫pdf = {integral}",
                    case.name,
                    F::NAME
                );
            }
        }
        let name = &case.name;
        assert_eq!(s.cdf(lo), F::ZERO, "{name}");
        assert_eq!(s.cdf(F::infinity()), F::ONE, "{name}");
        assert_eq!(s.cdf(F::neg_infinity()), F::ZERO, "{name}");
        assert!(s.cdf(F::nan()).is_nan(), "{name}");
        assert_eq!(s.pdf(F::nan()), F::ZERO, "{name}");
        assert_eq!(s.pdf(lo - F::ONE), F::ZERO, "{name}");
        assert_eq!(s.invert(F::infinity()), F::ONE_MINUS_EPSILON, "{name}");
        assert_eq!(s.invert(F::neg_infinity()), F::ZERO, "{name}");
    }
}

#[test]
fn cdf_is_integral_of_pdf_f32() {
    cdf_is_integral_of_pdf::<f32>();
}

#[test]
fn cdf_is_integral_of_pdf_f64() {
    cdf_is_integral_of_pdf::<f64>();
}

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

fn inverses_are_never_nan<F: CliFloat>() {
    // Tests written `err > tol` let NaN pass; pbrt's smoothstep inverse always returned NaN
    // (shared/REFERENCE.md; the root package's `tests/reference_failure_modes.rs` keeps the
    // helpers' half of this failure mode).
    let mut us: Vec<F> = edge_uniforms::<F>(256);
    us.extend((0..1024).map(|k| F::from_f64(f64::from(k) / 1024.0)));
    for case in cases::<F>() {
        let s = case.sampler.as_ref();
        for &u in &us {
            let x = s.sample(u);
            let back = s.invert(x);
            let err = (back.into_f64() - u.into_f64()).abs();
            // Written so that NaN fails: `err <= tol`, never `!(err > tol)`.
            let spacing = (x.abs().next_up() - x.abs()).into_f64();
            let tol = 4.0 * (F::epsilon().into_f64() + s.pdf(x).into_f64() * spacing);
            assert!(
                err <= tol,
                "[{}] {}: invert(sample({u:e})) = {back:e}",
                F::NAME,
                case.name
            );
        }
    }
    assert!(!within_ulps(F::nan(), F::nan(), u64::MAX - 1));
    assert_eq!(ulp_distance(F::nan(), F::ONE), u64::MAX);
}

#[test]
fn inverses_are_never_nan_f32() {
    inverses_are_never_nan::<f32>();
}

#[test]
fn inverses_are_never_nan_f64() {
    inverses_are_never_nan::<f64>();
}

// --- the tables of the mc-inversion docs (printed, not checked) ------------------------------

fn roundtrips<F: CliFloat>(cases: &[Case<F>]) -> Vec<(f64, f64)> {
    let us = uniform_grid::<F>();
    cases
        .iter()
        .map(|case| {
            let mut worst = (0.0f64, 0.0f64);
            for &u in &us {
                let (n, r, _) = roundtrip_errors(case.sampler.as_ref(), u);
                worst = (worst.0.max(n), worst.1.max(r));
            }
            worst
        })
        .collect()
}

/// Steps back between adjacent inputs: for 2¹⁶ starts `k/2¹⁶`, the next 256 floats after each.
/// Returns (violations, the largest step back in ulps of the sample).
fn monotonicity<F: CliFloat>(case: &Case<F>) -> (usize, u64) {
    let mut violations = 0;
    let mut worst = 0;
    for k in 0..1u32 << 16 {
        let mut u = F::from_f64(k as f64 / 65536.0);
        let mut previous = case.sampler.sample(u);
        for _ in 0..256 {
            u = u.next_up();
            if u >= F::ONE {
                break;
            }
            let x = case.sampler.sample(u);
            if x < previous {
                violations += 1;
                worst = worst.max(ulp_distance(x, previous));
            }
            previous = x;
        }
    }
    (violations, worst)
}

#[test]
#[ignore = "prints the monotonicity table; run in release with --nocapture"]
fn print_monotonicity_table() {
    println!(
        "| sampler | f32 steps back (count / worst ulps) | f64 steps back (count / worst ulps) |"
    );
    println!("|---|---|---|");
    for (single, double) in cases::<f32>().iter().zip(&cases::<f64>()) {
        let (a, b) = (monotonicity(single), monotonicity(double));
        println!(
            "| {} | {} / {} | {} / {} |",
            single.name, a.0, a.1, b.0, b.1
        );
    }
}

/// For each sampler and precision, over the edge uniforms and the grid `k/2¹⁶`: the largest
/// round-trip error in units of `ε_F + p(x)·ulp(x)` and in raw `ε_F`; for f32, the largest
/// distance in ulps of `sample(u)` from the f64 sampler's value (correctly rounded first; at
/// u = 0 also from its value at 2⁻¹⁴⁹, for the samplers that read 0 as their type's smallest
/// positive value).
#[test]
#[ignore = "prints the accuracy table; run in release with --nocapture"]
fn print_accuracy_table() {
    let us = uniform_grid::<f32>();
    let singles = cases::<f32>();
    let doubles = cases::<f64>();
    let r32 = roundtrips(&singles);
    let r64 = roundtrips(&doubles);
    println!(
        "| sampler | f32 sample vs f64 (ulps) | f32 round trip (res / ε) | f64 round trip (res / ε) |"
    );
    println!("|---|---|---|---|");
    for (k, (single, double)) in singles.iter().zip(&doubles).enumerate() {
        let mut worst = 0u64;
        for &u in &us {
            let x = single.sampler.sample(u);
            let mut ulps = ulps_from_reference(x, double.sampler.sample(f64::from(u)));
            if u == 0.0 {
                // The normal family and the logistic read u = 0 as the smallest positive
                // value of their own type: 2⁻¹⁴⁹ in f32.
                let smallest = f64::from(f32::from_bits(1));
                ulps = ulps.min(ulps_from_reference(x, double.sampler.sample(smallest)));
            }
            worst = worst.max(ulps);
        }
        let (a, b) = (&r32[k], &r64[k]);
        println!(
            "| {} | {} | {:.2} / {:.2} | {:.2} / {:.2} |",
            single.name, worst, a.0, a.1, b.0, b.1
        );
    }
}
