//! Bilinear, PiecewiseBilinear2D, ConditionalBilinear2D, IrregularPiecewiseLinear1D and
//! WeightedReservoir, in f32 and f64: normalization by quadrature, round trips with the worst
//! error measured (printed with `--nocapture`), the edge uniforms, zero rows/cells/segments
//! never sampled, typed errors, and fixed-seed χ² checks of sampled frequencies.
//!
//! Every χ² check uses the critical value at α = 10⁻³ by Wilson–Hilferty, which for the
//! degrees of freedom here (1 to ~250) lies 0–3% above the exact quantile, so each check's
//! false-alarm rate is at most 10⁻³; with the 18 checks below, a correct implementation fails
//! a given seed with probability below 1.8%. The seeds are fixed, so the outcome is
//! deterministic.
//!
//! (Over 600 lines: five samplers, each with its invariants, quadrature, round trips, an
//! independent cross-check, χ² and errors in both precisions, sharing the 2D and χ² helpers
//! at the top.)

mod common;

use common::{Case, check_point, integrate_pdf, spacing, uniform_grid};
use mc_core::{Float, Sampler, Vector2};
use mc_inversion::{
    Bilinear, ConditionalBilinear2D, InversionError, IrregularPiecewiseLinear1D,
    PiecewiseBilinear2D, PiecewiseLinear1D, WeightedReservoir,
};
use mc_rng::Pcg32;

/// Parameters go through f32 first, so that the f32 and f64 cases are the same distribution.
fn f<F: Float>(x: f64) -> F {
    F::from_f64(x as f32 as f64)
}

fn fs<F: Float>(xs: &[f64]) -> Vec<F> {
    xs.iter().map(|&x| f(x)).collect()
}

/// The χ² quantile at 1 − 10⁻³ by Wilson–Hilferty: k(1 − 2/9k + z√(2/9k))³, z = Φ⁻¹(0.999).
fn chi2_critical(degrees_of_freedom: usize) -> f64 {
    let k = degrees_of_freedom as f64;
    let z = 3.090_232_306_167_813;
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Pearson's χ² of `observed` against `expected` probabilities (zero-probability outcomes
/// must have zero counts, checked here), with its degrees of freedom.
fn chi2(observed: &[u64], probabilities: &[f64]) -> (f64, usize) {
    let n: u64 = observed.iter().sum();
    let mut statistic = 0.0;
    let mut cells = 0;
    for (&o, &p) in observed.iter().zip(probabilities) {
        if p == 0.0 {
            assert_eq!(o, 0, "a zero-probability outcome was drawn");
            continue;
        }
        let e = p * n as f64;
        assert!(e >= 5.0, "expected count {e} too small for χ²");
        statistic += (o as f64 - e).powi(2) / e;
        cells += 1;
    }
    (statistic, cells - 1)
}

fn assert_chi2(name: &str, observed: &[u64], probabilities: &[f64]) {
    let (statistic, dof) = chi2(observed, probabilities);
    let critical = chi2_critical(dof);
    assert!(
        statistic <= critical,
        "{name}: χ² = {statistic} > {critical} ({dof} dof)"
    );
}

// ---------------------------------------------------------------------------------------------
// IrregularPiecewiseLinear1D

fn irregular_cases<F: Float>() -> Vec<Case<F>> {
    let tables: [(&str, &[f64], &[f64]); 6] = [
        ("triangle [0,1,4]", &[0.0, 1.0, 4.0], &[0.0, 1.0, 0.0]),
        (
            "zeros at both ends [-3,-1.19,-0.5,2,10]",
            &[-3.0, -1.19, -0.5, 2.0, 10.0],
            &[0.0, 0.0, 1.0, 3.0, 0.0],
        ),
        (
            "interior zero segment [1e-3,2e-3,1,1000]",
            &[1e-3, 2e-3, 1.0, 1000.0],
            &[5.0, 0.0, 0.0, 2.0],
        ),
        (
            "spectrum [380,400,455.5,500,780]",
            &[380.0, 400.0, 455.5, 500.0, 780.0],
            &[0.1, 1e-5, 3.0, 3.0, 0.0],
        ),
        (
            "across zero [-1,1e-30,1]",
            &[-1.0, 1e-30, 1.0],
            &[1.0, 1.0, 1.0],
        ),
        (
            "far from zero [1e4,1e4+1,1e4+3]",
            &[1e4, 1e4 + 1.0, 1e4 + 3.0],
            &[2.0, 0.0, 7.0],
        ),
    ];
    tables
        .iter()
        .map(|&(name, positions, values)| Case {
            name: name.to_string(),
            sampler: std::sync::Arc::new(
                IrregularPiecewiseLinear1D::<F>::new(&fs(positions), &fs(values)).unwrap(),
            ),
            roundtrip_eps: 4.0,
        })
        .collect()
}

fn irregular_invariants<F: Float>() {
    // Every k/2¹⁴ and every edge value of the shared grid (a quarter of it, for debug time).
    let us: Vec<F> = uniform_grid::<F>()
        .into_iter()
        .filter(|u| {
            let u = u.into_f64();
            (u * 16384.0).fract() == 0.0 || (u * 65536.0).fract() != 0.0
        })
        .collect();
    for case in irregular_cases::<F>() {
        let s = case.sampler.as_ref();
        let mut previous = F::neg_infinity();
        let (mut worst, mut worst_raw) = (0.0f64, 0.0f64);
        for &u in &us {
            // Finite, in the support, pdf > 0 (no zero segment or zero node), sample_with_pdf
            // consistent, invert in [0, 1), round trip within the stated bound.
            check_point(&case, u);
            let x = s.sample(u);
            assert!(
                x >= previous,
                "{} [{}]: not monotone at u = {u:e}",
                case.name,
                F::NAME
            );
            previous = x;
            let (normalized, raw, _) = common::roundtrip_errors(s, u);
            worst = worst.max(normalized);
            worst_raw = worst_raw.max(raw);
        }
        println!(
            "Irregular {} [{}]: worst round trip {worst:.3} (ε + p·ulp), {worst_raw:.3} ε",
            case.name,
            F::NAME
        );
        // The edges.
        let (lo, hi) = s.support();
        for u in [F::ZERO, F::ONE_MINUS_EPSILON] {
            let x = s.sample(u);
            assert!(x >= lo && x <= hi && s.pdf(x) > F::ZERO);
        }
        assert_eq!(s.invert(lo), F::ZERO);
        assert_eq!(s.invert(hi), F::ONE_MINUS_EPSILON);
        assert_eq!(s.cdf(hi), F::ONE);
        assert_eq!(s.pdf(lo.next_down()), F::ZERO);
        assert_eq!(s.pdf(hi.next_up()), F::ZERO);
        assert_eq!(s.pdf(F::nan()), F::ZERO);
        assert!(s.cdf(F::nan()).is_nan() && s.invert(F::nan()).is_nan());
    }
}

#[test]
fn irregular_invariants_f32() {
    irregular_invariants::<f32>();
}

#[test]
fn irregular_invariants_f64() {
    irregular_invariants::<f64>();
}

fn irregular_pdf_integrates_to_one_and_cdf_matches<F: Float>() {
    for case in irregular_cases::<F>() {
        let s = case.sampler.as_ref();
        let (lo, hi) = s.support();
        // Midpoint rule (200 000 points); O(h²) on the kinks.
        let integral = integrate_pdf(s, 0.0);
        assert!(
            (integral - 1.0).abs() <= 1e-4,
            "{} [{}]: ∫pdf = {integral}",
            case.name,
            F::NAME
        );
        // cdf against the trapezoid rule on the quadrature nodes as rounded to F (exact on
        // each linear piece, up to the pieces cut by the quadrature nodes), at a few points.
        let (lo, hi) = (lo.into_f64(), hi.into_f64());
        for fraction in [0.37, 0.9] {
            let x = F::from_f64(lo + fraction * (hi - lo)).into_f64();
            let n = 100_000;
            let h = (x - lo) / n as f64;
            let node = |k: usize| F::from_f64(lo + k as f64 * h);
            let trapezoid: f64 = (0..n)
                .map(|k| {
                    let (a, b) = (node(k), node(k + 1));
                    let width = b.into_f64() - a.into_f64();
                    0.5 * (s.pdf(a).into_f64() + s.pdf(b).into_f64()) * width
                })
                .sum();
            let cdf = s.cdf(F::from_f64(x)).into_f64();
            assert!(
                (cdf - trapezoid).abs() <= 1e-4,
                "{} [{}]: cdf({x}) = {cdf} vs ∫pdf = {trapezoid}",
                case.name,
                F::NAME
            );
        }
    }
}

#[test]
fn irregular_pdf_integrates_to_one_and_cdf_matches_f32() {
    irregular_pdf_integrates_to_one_and_cdf_matches::<f32>();
}

#[test]
fn irregular_pdf_integrates_to_one_and_cdf_matches_f64() {
    irregular_pdf_integrates_to_one_and_cdf_matches::<f64>();
}

/// With equally spaced positions it is a PiecewiseLinear1D: an independent implementation of
/// the same distribution (the grid arithmetic differs, so allow a few ulps).
fn irregular_matches_uniform_spacing<F: Float>() {
    let values = fs(&[0.0, 2.0, 1e-3, 5.0, 5.0, 0.0, 1.0]);
    let positions: Vec<F> = (0..values.len())
        .map(|i| F::from_f64(i as f64 * 0.5))
        .collect();
    let irregular = IrregularPiecewiseLinear1D::new(&positions, &values).unwrap();
    let regular = PiecewiseLinear1D::new(&values, F::ZERO, F::from_f64(3.0)).unwrap();
    assert_eq!(irregular.integral(), regular.integral());
    let mut worst = 0u64;
    for &u in &uniform_grid::<F>() {
        let (a, b) = (irregular.sample(u), regular.sample(u));
        worst = worst.max(mc_core::ulp::ulp_distance(a, b));
        let (pa, pb) = (irregular.pdf(a).into_f64(), regular.pdf(a).into_f64());
        assert!(
            (pa - pb).abs() <= 4.0 * F::epsilon().into_f64() * pb,
            "{pa} vs {pb}"
        );
    }
    println!(
        "Irregular vs PiecewiseLinear1D [{}]: ≤ {worst} ulps",
        F::NAME
    );
    assert!(worst <= 4, "{worst} ulps");
}

#[test]
fn irregular_matches_uniform_spacing_f32() {
    irregular_matches_uniform_spacing::<f32>();
}

#[test]
fn irregular_matches_uniform_spacing_f64() {
    irregular_matches_uniform_spacing::<f64>();
}

fn irregular_errors<F: Float>() {
    let new = |p: &[f64], v: &[f64]| IrregularPiecewiseLinear1D::<F>::new(&fs(p), &fs(v));
    assert_eq!(
        new(&[0.0, 1.0, 2.0], &[1.0, 1.0]),
        Err(InversionError::NodeCountMismatch {
            positions: 3,
            values: 2
        })
    );
    assert_eq!(new(&[], &[]), Err(InversionError::EmptyTable));
    assert_eq!(
        new(&[0.0], &[1.0]),
        Err(InversionError::TooFewEntries {
            minimum: 2,
            found: 1
        })
    );
    assert!(matches!(
        new(&[0.0, f64::NAN, 2.0], &[1.0; 3]),
        Err(InversionError::InvalidPosition { index: 1, value }) if value.is_nan()
    ));
    assert_eq!(
        new(&[0.0, 1.0, f64::INFINITY], &[1.0; 3]),
        Err(InversionError::InvalidPosition {
            index: 2,
            value: f64::INFINITY
        })
    );
    assert_eq!(
        new(&[0.0, 1.0, 1.0], &[1.0; 3]),
        Err(InversionError::PositionsNotIncreasing {
            index: 2,
            previous: 1.0,
            value: 1.0
        })
    );
    assert_eq!(
        new(&[0.0, 2.0, 1.0], &[1.0; 3]),
        Err(InversionError::PositionsNotIncreasing {
            index: 2,
            previous: 2.0,
            value: 1.0
        })
    );
    assert_eq!(
        new(&[0.0, 1.0, 2.0], &[1.0, -1.0, 1.0]),
        Err(InversionError::InvalidEntry {
            index: 1,
            value: -1.0
        })
    );
    assert!(matches!(
        new(&[0.0, 1.0], &[f64::NAN, 1.0]),
        Err(InversionError::InvalidEntry { index: 0, .. })
    ));
    assert_eq!(
        new(&[0.0, 1.0, 2.0], &[0.0; 3]),
        Err(InversionError::AllZero { entries: 3 })
    );
    let error = new(&[0.0, 1.0, 2.0], &[1.0, 1.0]).unwrap_err().to_string();
    assert!(error.contains('3') && error.contains('2'), "{error}");
    let error = new(&[0.0, 2.0, 1.0], &[1.0; 3]).unwrap_err().to_string();
    assert!(error.contains("position 2"), "{error}");
}

#[test]
fn irregular_errors_f32() {
    irregular_errors::<f32>();
    // A span that overflows f32's density (nodes 10⁻⁴⁵ apart): a typed error.
    let tiny = f32::from_bits(1);
    assert!(matches!(
        IrregularPiecewiseLinear1D::<f32>::new(&[0.0, tiny], &[1.0, 1.0]),
        Err(InversionError::InvalidDomain { .. })
    ));
}

#[test]
fn irregular_errors_f64() {
    irregular_errors::<f64>();
    assert!(matches!(
        IrregularPiecewiseLinear1D::<f64>::new(&[-f64::MAX, f64::MAX], &[1.0, 1.0]),
        Err(InversionError::InvalidDomain { .. })
    ));
}

// ---------------------------------------------------------------------------------------------
// Bilinear and PiecewiseBilinear2D: shared 2D checks

/// The u grid for 2D checks: 129 × 129 points k/128 (the last replaced by ONE_MINUS_EPSILON)
/// plus the edge values in both coordinates.
fn uniform_grid_2d<F: Float>() -> Vec<[F; 2]> {
    let mut axis: Vec<F> = (0..128).map(|k| F::from_f64(k as f64 / 128.0)).collect();
    axis.extend([
        F::ONE_MINUS_EPSILON,
        F::ONE_MINUS_EPSILON.next_down(),
        F::min_positive_value(),
        F::epsilon(),
        F::from_f64(1.0 / 3.0),
    ]);
    let mut grid = Vec::with_capacity(axis.len() * axis.len());
    for &u1 in &axis {
        for &u0 in &axis {
            grid.push([u0, u1]);
        }
    }
    grid
}

/// Worst round-trip errors of a 2D sampler per coordinate, in units of `ε + p·ulp` (p the
/// marginal density of y for u₁, the conditional density of x for u₀, from `marginal`), and
/// in raw ε.
#[derive(Default, Debug)]
struct Worst {
    normalized: [f64; 2],
    raw: [f64; 2],
    /// Coordinates whose round trip failed where the pdf is subnormal in F.
    subnormal: usize,
}

/// The checks every 2D sampler here must pass at every `u` of the grid; `marginal(y)` is the
/// exact marginal density of the second coordinate, `domain` the rectangle.
fn check_2d<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec2>>(
    name: &str,
    s: &S,
    domain: ([f64; 2], [f64; 2]),
    marginal: impl Fn(F) -> f64,
    bound: f64,
) -> Worst {
    let eps = F::epsilon().into_f64();
    let mut worst = Worst::default();
    for u in uniform_grid_2d::<F>() {
        let p = s.sample(u);
        let (x, y) = (p.x(), p.y());
        assert!(
            x.is_finite() && y.is_finite(),
            "{name} [{}]: sample({u:?}) = ({x:e}, {y:e})",
            F::NAME
        );
        let (lo, hi) = domain;
        assert!(
            x.into_f64() >= lo[0]
                && x.into_f64() <= hi[0]
                && y.into_f64() >= lo[1]
                && y.into_f64() <= hi[1],
            "{name} [{}]: sample({u:?}) = ({x:e}, {y:e}) outside",
            F::NAME
        );
        let pdf = s.pdf(p);
        assert!(
            pdf > F::ZERO && pdf.is_finite(),
            "{name} [{}]: pdf(sample({u:?}) = ({x:e}, {y:e})) = {pdf:e}",
            F::NAME
        );
        let (q, pdf2) = s.sample_with_pdf(u);
        assert!(q.x() == x && q.y() == y && pdf2 == pdf);
        let back = s.invert(p);
        for k in 0..2 {
            assert!(
                back[k] >= F::ZERO && back[k] < F::ONE,
                "{name} [{}]: invert = {back:?}",
                F::NAME
            );
        }
        let m = marginal(y);
        let densities = [pdf.into_f64() / m, m];
        let coordinates = [x, y];
        for k in 0..2 {
            let raw = (back[k].into_f64() - u[k].into_f64()).abs();
            let normalized = raw / (eps + densities[k] * spacing(coordinates[k]));
            if pdf < F::min_positive_value() && !(normalized <= bound) {
                // A density below F's normal range (within ~10⁻³⁸ of a zero corner or edge
                // in f32): the sample was moved to the nearest point where the density is
                // representable, so the round trip cannot hold there. Counted, not asserted.
                worst.subnormal += 1;
                continue;
            }
            assert!(
                normalized <= bound,
                "{name} [{}]: round trip of u{k} at {u:?}: {normalized} (raw {raw:e})",
                F::NAME
            );
            worst.normalized[k] = worst.normalized[k].max(normalized);
            worst.raw[k] = worst.raw[k].max(raw / eps);
        }
    }
    println!(
        "{name} [{}]: worst round trip u0 {:.3} / u1 {:.3} (ε + p·ulp); raw {:.3} / {:.3} ε; {} moved samples (subnormal pdf) not asserted",
        F::NAME,
        worst.normalized[0],
        worst.normalized[1],
        worst.raw[0],
        worst.raw[1],
        worst.subnormal
    );
    worst
}

/// Midpoint rule on an `n[0] × n[1]` grid over the rectangle.
fn integrate_2d<F: Float>(
    pdf: impl Fn(F, F) -> F,
    (lo, hi): ([f64; 2], [f64; 2]),
    n: [usize; 2],
) -> f64 {
    let (hx, hy) = ((hi[0] - lo[0]) / n[0] as f64, (hi[1] - lo[1]) / n[1] as f64);
    let mut sum = 0.0;
    for j in 0..n[1] {
        for i in 0..n[0] {
            let x = F::from_f64(lo[0] + (i as f64 + 0.5) * hx);
            let y = F::from_f64(lo[1] + (j as f64 + 0.5) * hy);
            sum += pdf(x, y).into_f64();
        }
    }
    sum * hx * hy
}

// ---------------------------------------------------------------------------------------------
// Bilinear

const CORNER_SETS: [[f64; 4]; 7] = [
    [1.0, 2.0, 3.0, 4.0],
    [0.0, 1.0, 0.0, 1.0],
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 5.0],
    [0.0, 0.0, 1.0, 1.0],
    [1e-30, 1.0, 1.0, 1.0],
    [0.0, 7.0, 7.0, 0.0],
];

fn bilinear_marginal<F: Float>(b: &Bilinear<F>) -> impl Fn(F) -> f64 + '_ {
    // The pdf is linear in x along y = const: ∫₀¹ p dx = (p(0, y) + p(1, y))/2.
    move |y| {
        let at = |x: F| b.pdf(F::Vec2::new(x, y)).into_f64();
        0.5 * (at(F::ZERO) + at(F::ONE))
    }
}

fn bilinear_invariants<F: Float>() {
    for corners in CORNER_SETS {
        let b = Bilinear::<F>::new(corners.map(f)).unwrap();
        let name = format!("Bilinear {corners:?}");
        check_2d(&name, &b, ([0.0; 2], [1.0; 2]), bilinear_marginal(&b), 4.0);
        let integral = integrate_2d(
            |x, y| b.pdf(F::Vec2::new(x, y)),
            ([0.0; 2], [1.0; 2]),
            [400; 2],
        );
        assert!(
            (integral - 1.0).abs() <= 1e-6,
            "{name} [{}]: ∫pdf = {integral}",
            F::NAME
        );
        assert_eq!(b.pdf(F::Vec2::new(F::ONE.next_up(), F::HALF)), F::ZERO);
        assert_eq!(
            b.pdf(F::Vec2::new(F::HALF, -F::min_positive_value())),
            F::ZERO
        );
        assert_eq!(b.pdf(F::Vec2::new(F::nan(), F::HALF)), F::ZERO);
    }
}

#[test]
fn bilinear_invariants_f32() {
    bilinear_invariants::<f32>();
}

#[test]
fn bilinear_invariants_f64() {
    bilinear_invariants::<f64>();
}

/// The inverse is the pair of CDFs: check it against quadrature of the pdf.
fn bilinear_invert_is_the_cdf<F: Float>() {
    let b = Bilinear::<F>::new(fs(&[1.0, 2.0, 0.0, 4.0]).try_into().unwrap()).unwrap();
    let pdf = |x: f64, y: f64| {
        b.pdf(F::Vec2::new(F::from_f64(x), F::from_f64(y)))
            .into_f64()
    };
    let n = 2000;
    for (x, y) in [(0.3, 0.6), (0.9, 0.1), (0.5, 0.5)] {
        // P(y) = ∫₀^y ∫₀¹ p; P(x | y) = ∫₀^x p(·, y) / ∫₀¹ p(·, y); midpoint rule (exact for
        // the linear x direction, O(h²) in y).
        let marginal_at = |t: f64| 0.5 * (pdf(0.0, t) + pdf(1.0, t));
        let hy = y / n as f64;
        let cdf_y: f64 = (0..n)
            .map(|k| marginal_at((k as f64 + 0.5) * hy) * hy)
            .sum();
        let hx = x / n as f64;
        let partial: f64 = (0..n).map(|k| pdf((k as f64 + 0.5) * hx, y) * hx).sum();
        let cdf_x = partial / marginal_at(y);
        let u = b.invert(F::Vec2::new(F::from_f64(x), F::from_f64(y)));
        let tolerance = 1e-6 + 4.0 * F::epsilon().into_f64();
        assert!(
            (u[1].into_f64() - cdf_y).abs() <= tolerance
                && (u[0].into_f64() - cdf_x).abs() <= tolerance,
            "[{}] invert({x}, {y}) = {u:?} vs ({cdf_x}, {cdf_y})",
            F::NAME
        );
    }
}

#[test]
fn bilinear_invert_is_the_cdf_f32() {
    bilinear_invert_is_the_cdf::<f32>();
}

#[test]
fn bilinear_invert_is_the_cdf_f64() {
    bilinear_invert_is_the_cdf::<f64>();
}

fn bilinear_equal_corners_are_uniform_exactly<F: Float>() {
    for value in [1.0, 0.25, 3e-20, 7e30] {
        let b = Bilinear::<F>::new([f(value); 4]).unwrap();
        for u in uniform_grid_2d::<F>() {
            let p = b.sample(u);
            assert!(
                p.x() == u[0] && p.y() == u[1],
                "[{}] {value}: sample({u:?}) = ({:e}, {:e})",
                F::NAME,
                p.x(),
                p.y()
            );
            assert_eq!(b.pdf(p), F::ONE);
            assert_eq!(b.invert(p), u);
        }
    }
}

#[test]
fn bilinear_equal_corners_are_uniform_exactly_f32() {
    bilinear_equal_corners_are_uniform_exactly::<f32>();
}

#[test]
fn bilinear_equal_corners_are_uniform_exactly_f64() {
    bilinear_equal_corners_are_uniform_exactly::<f64>();
}

fn bilinear_errors<F: Float>() {
    assert_eq!(
        Bilinear::<F>::new([F::ZERO; 4]),
        Err(InversionError::AllZero { entries: 4 })
    );
    assert_eq!(
        Bilinear::<F>::new([F::ONE, F::ONE, -F::ONE, F::ONE]),
        Err(InversionError::InvalidEntry {
            index: 2,
            value: -1.0
        })
    );
    assert!(matches!(
        Bilinear::<F>::new([F::nan(), F::ONE, F::ONE, F::ONE]),
        Err(InversionError::InvalidEntry { index: 0, value }) if value.is_nan()
    ));
    assert_eq!(
        Bilinear::<F>::new([F::ONE, F::ONE, F::ONE, F::infinity()]),
        Err(InversionError::InvalidEntry {
            index: 3,
            value: f64::INFINITY
        })
    );
    // The largest finite corners are fine (the sum is taken after scaling).
    let huge = Bilinear::<F>::new([F::max_value(); 4]).unwrap();
    assert_eq!(huge.pdf(F::Vec2::new(F::HALF, F::HALF)), F::ONE);
    assert_eq!(huge.corners(), [F::max_value(); 4]);
}

#[test]
fn bilinear_errors_f32() {
    bilinear_errors::<f32>();
}

#[test]
fn bilinear_errors_f64() {
    bilinear_errors::<f64>();
}

/// χ² over a 16 × 16 grid of cells: each cell's exact probability is the bilinear integral
/// (the corner average of its four corners' pdf, times its area).
fn bilinear_chi2<F: Float>(seed: u64) {
    let b = Bilinear::<F>::new(fs(&[0.0, 1.0, 3.0, 0.5]).try_into().unwrap()).unwrap();
    let cells = 16;
    let probability = |i: usize, j: usize| {
        let at = |a: usize, c: usize| {
            let p = F::Vec2::new(
                F::from_f64(a as f64 / cells as f64),
                F::from_f64(c as f64 / cells as f64),
            );
            b.pdf(p).into_f64()
        };
        (at(i, j) + at(i + 1, j) + at(i, j + 1) + at(i + 1, j + 1)) / 4.0 / (cells * cells) as f64
    };
    let probabilities: Vec<f64> = (0..cells * cells)
        .map(|k| probability(k % cells, k / cells))
        .collect();
    let mut rng = Pcg32::new(seed, 15);
    let mut counts = vec![0u64; cells * cells];
    for _ in 0..40_000 {
        let p = b.sample(rng.uniform_2d());
        let i = ((p.x().into_f64() * cells as f64) as usize).min(cells - 1);
        let j = ((p.y().into_f64() * cells as f64) as usize).min(cells - 1);
        counts[j * cells + i] += 1;
    }
    // Pool the cells expected below 5 (near the zero corner) into one.
    let (mut pooled_count, mut pooled_p) = (0u64, 0.0);
    let (mut observed, mut expected) = (Vec::new(), Vec::new());
    for (&c, &p) in counts.iter().zip(&probabilities) {
        if p * 40_000.0 < 5.0 {
            pooled_count += c;
            pooled_p += p;
        } else {
            observed.push(c);
            expected.push(p);
        }
    }
    if pooled_p > 0.0 {
        observed.push(pooled_count);
        expected.push(pooled_p);
    }
    assert_chi2(&format!("Bilinear χ² [{}]", F::NAME), &observed, &expected);
}

#[test]
fn bilinear_frequencies_match_the_pdf() {
    bilinear_chi2::<f32>(1);
    bilinear_chi2::<f64>(2);
}

// ---------------------------------------------------------------------------------------------
// PiecewiseBilinear2D

struct Table {
    name: &'static str,
    values: &'static [f64],
    columns: usize,
    rows: usize,
    min: [f64; 2],
    max: [f64; 2],
}

const TABLES: [Table; 4] = [
    Table {
        name: "4×3 with a zero node row and a zero column",
        values: &[
            0.0, 1.0, 2.0, 1.0, //
            0.0, 0.0, 0.0, 0.0, //
            0.0, 3.0, 0.5, 4.0,
        ],
        columns: 4,
        rows: 3,
        min: [0.0, 0.0],
        max: [2.0, 1.0],
    },
    Table {
        name: "5×4 with zero cells inside, off zero",
        values: &[
            1.0, 1.0, 0.0, 0.0, 2.0, //
            1.0, 1.0, 0.0, 0.0, 2.0, //
            0.0, 0.0, 0.0, 0.0, 0.0, //
            0.0, 0.0, 0.0, 5.0, 1e-3,
        ],
        columns: 5,
        rows: 4,
        min: [-67.4, 10.0],
        max: [-1.19, 13.0],
    },
    Table {
        name: "3×5 leading and trailing zero rows",
        values: &[
            0.0, 0.0, 0.0, //
            0.0, 0.0, 0.0, //
            1.0, 2.0, 3.0, //
            0.0, 0.0, 0.0, //
            0.0, 0.0, 0.0,
        ],
        columns: 3,
        rows: 5,
        min: [0.0, -1.0],
        max: [1.0, 1.0],
    },
    Table {
        name: "2×2 one lit corner",
        values: &[0.0, 0.0, 0.0, 1.0],
        columns: 2,
        rows: 2,
        min: [0.0, 0.0],
        max: [1.0, 1.0],
    },
];

fn build<F: Float>(t: &Table) -> PiecewiseBilinear2D<F> {
    PiecewiseBilinear2D::new(&fs(t.values), t.columns, t.rows, t.min.map(f), t.max.map(f)).unwrap()
}

/// The domain as the sampler stores it (after rounding through f32).
fn domain_of<F: Float>(t: &Table) -> ([f64; 2], [f64; 2]) {
    (
        t.min.map(|v| f::<F>(v).into_f64()),
        t.max.map(|v| f::<F>(v).into_f64()),
    )
}

/// The exact marginal of y: along y = const the pdf is linear between node columns, so the
/// trapezoid rule over the columns is exact.
fn table_marginal<F: Float, S: Sampler<F, Point = F::Vec2>>(
    s: &S,
    columns: usize,
    (lo, hi): ([f64; 2], [f64; 2]),
) -> impl Fn(F) -> f64 + '_ {
    let n = columns - 1;
    move |y| {
        let h = (hi[0] - lo[0]) / n as f64;
        (0..n)
            .map(|i| {
                let at = |k: usize| {
                    let x = if k == n { hi[0] } else { lo[0] + k as f64 * h };
                    s.pdf(F::Vec2::new(F::from_f64(x), y)).into_f64()
                };
                0.5 * (at(i) + at(i + 1)) * h
            })
            .sum()
    }
}

fn table_invariants<F: Float>() {
    for t in &TABLES {
        let s = build::<F>(t);
        let domain = domain_of::<F>(t);
        check_2d(
            t.name,
            &s,
            domain,
            table_marginal(&s, t.columns, domain),
            8.0,
        );
        // Midpoint rule on a grid aligned with the cells: exact for a bilinear cell (its
        // mean is its centre value), so only rounding remains.
        let (lo, hi) = domain;
        let sub = 40;
        let n = [sub * (t.columns - 1), sub * (t.rows - 1)];
        let integral = integrate_2d(|x, y| s.pdf(F::Vec2::new(x, y)), domain, n);
        let tolerance = if F::MANTISSA_DIGITS == 24 {
            1e-5
        } else {
            1e-12
        };
        assert!(
            (integral - 1.0).abs() <= tolerance,
            "{} [{}]: ∫pdf = {integral}",
            t.name,
            F::NAME
        );
        assert_eq!(
            s.pdf(F::Vec2::new(
                F::from_f64(hi[0]).next_up(),
                F::from_f64(lo[1])
            )),
            F::ZERO
        );
        assert_eq!(s.pdf(F::Vec2::new(F::from_f64(lo[0]), F::nan())), F::ZERO);
        assert!(s.invert(F::Vec2::new(F::nan(), F::ZERO))[0].is_nan());
    }
}

#[test]
fn table_invariants_f32() {
    table_invariants::<f32>();
}

#[test]
fn table_invariants_f64() {
    table_invariants::<f64>();
}

/// A 2×2 table over the unit square is a [`Bilinear`]: an independent path to the same
/// distribution (the normalizations differ, so allow a few ulps).
fn table_matches_bilinear<F: Float>() {
    for corners in CORNER_SETS {
        let b = Bilinear::<F>::new(corners.map(f)).unwrap();
        let s = PiecewiseBilinear2D::<F>::new(&corners.map(f), 2, 2, [F::ZERO; 2], [F::ONE; 2])
            .unwrap();
        let mut worst = 0u64;
        for u in uniform_grid_2d::<F>() {
            let (p, q) = (b.sample(u), s.sample(u));
            let d = mc_core::ulp::ulp_distance(p.x(), q.x())
                .max(mc_core::ulp::ulp_distance(p.y(), q.y()));
            worst = worst.max(d);
            let (pb, ps) = (b.pdf(p).into_f64(), s.pdf(p).into_f64());
            assert!((pb - ps).abs() <= 8.0 * F::epsilon().into_f64() * pb);
        }
        println!(
            "PiecewiseBilinear2D vs Bilinear {corners:?} [{}]: ≤ {worst} ulps",
            F::NAME
        );
        assert!(worst <= 8, "{corners:?} [{}]: {worst} ulps", F::NAME);
    }
}

#[test]
fn table_matches_bilinear_f32() {
    table_matches_bilinear::<f32>();
}

#[test]
fn table_matches_bilinear_f64() {
    table_matches_bilinear::<f64>();
}

/// χ² over the table's cells, each cell's exact probability being its corner average times its
/// area; cells with four zero corners must never be hit.
fn table_chi2<F: Float>(t: &Table, seed: u64) {
    let s = build::<F>(t);
    let (lo, hi) = domain_of::<F>(t);
    let (nx, ny) = (t.columns - 1, t.rows - 1);
    let (hx, hy) = ((hi[0] - lo[0]) / nx as f64, (hi[1] - lo[1]) / ny as f64);
    let node = |i: usize, j: usize| t.values[j * t.columns + i];
    let total: f64 = (0..ny)
        .flat_map(|j| (0..nx).map(move |i| (i, j)))
        .map(|(i, j)| node(i, j) + node(i + 1, j) + node(i, j + 1) + node(i + 1, j + 1))
        .sum();
    let probabilities: Vec<f64> = (0..nx * ny)
        .map(|k| {
            let (i, j) = (k % nx, k / nx);
            (node(i, j) + node(i + 1, j) + node(i, j + 1) + node(i + 1, j + 1)) / total
        })
        .collect();
    let mut rng = Pcg32::new(seed, 150);
    let n = 20_000;
    let mut counts = vec![0u64; nx * ny];
    for _ in 0..n {
        let p = s.sample(rng.uniform_2d());
        // A sample on a cell edge is counted in the cell whose pdf lookup it gets; the edge has
        // measure zero, so this does not bias the test.
        let i = (((p.x().into_f64() - lo[0]) / hx) as usize).min(nx - 1);
        let j = (((p.y().into_f64() - lo[1]) / hy) as usize).min(ny - 1);
        counts[j * nx + i] += 1;
    }
    let (mut observed, mut expected) = (Vec::new(), Vec::new());
    let (mut pooled_count, mut pooled_p) = (0u64, 0.0);
    for (&c, &p) in counts.iter().zip(&probabilities) {
        if p == 0.0 {
            assert_eq!(c, 0, "{}: a zero cell was sampled", t.name);
        } else if p * n as f64 >= 5.0 {
            observed.push(c);
            expected.push(p);
        } else {
            pooled_count += c;
            pooled_p += p;
        }
    }
    if pooled_p > 0.0 {
        observed.push(pooled_count);
        expected.push(pooled_p);
    }
    if observed.len() > 1 {
        assert_chi2(
            &format!("{} χ² [{}]", t.name, F::NAME),
            &observed,
            &expected,
        );
    }
}

#[test]
fn table_frequencies_match_the_cells() {
    for (k, t) in TABLES.iter().take(3).enumerate() {
        table_chi2::<f32>(t, 10 + k as u64);
        table_chi2::<f64>(t, 20 + k as u64);
    }
}

fn table_errors<F: Float>() {
    let one = [F::ONE; 6];
    let (lo, hi) = ([F::ZERO; 2], [F::ONE; 2]);
    let new = |v: &[F], c, r| PiecewiseBilinear2D::<F>::new(v, c, r, lo, hi);
    assert_eq!(new(&one, 0, 6), Err(InversionError::EmptyTable));
    assert_eq!(
        new(&one, 6, 1),
        Err(InversionError::TooFewEntries {
            minimum: 2,
            found: 1
        })
    );
    assert_eq!(
        new(&one, 2, 2),
        Err(InversionError::LengthMismatch {
            expected: 4,
            found: 6
        })
    );
    assert_eq!(
        new(&one, usize::MAX, 2),
        Err(InversionError::SizeOverflow {
            requested: usize::MAX as u128 * 2,
            limit: usize::MAX
        })
    );
    let mut bad = one;
    bad[4] = -F::ONE;
    assert_eq!(
        new(&bad, 3, 2),
        Err(InversionError::InvalidEntry {
            index: 4,
            value: -1.0
        })
    );
    assert_eq!(
        new(&[F::ZERO; 6], 3, 2),
        Err(InversionError::AllZero { entries: 6 })
    );
    assert!(matches!(
        PiecewiseBilinear2D::<F>::new(&one, 3, 2, [F::ONE, F::ZERO], [F::ONE, F::ONE]),
        Err(InversionError::InvalidDomain { .. })
    ));
    assert!(matches!(
        PiecewiseBilinear2D::<F>::new(&one, 3, 2, [F::ZERO, F::nan()], [F::ONE, F::ONE]),
        Err(InversionError::InvalidDomain { .. })
    ));
    let s = new(&one, 3, 2).unwrap();
    assert_eq!((s.columns(), s.rows(), s.integral()), (3, 2, 1.0));
    assert_eq!(s.domain(), (lo, hi));
}

#[test]
fn table_errors_f32() {
    table_errors::<f32>();
    // Nodes so far apart in value that the small one's density underflows f32.
    let values = [f32::MAX / 8.0, 0.0, 0.0, f32::MAX / 8.0, 0.0, 1e-45];
    assert!(matches!(
        PiecewiseBilinear2D::<f32>::new(&values, 3, 2, [0.0; 2], [1.0; 2]),
        Err(InversionError::UnrepresentableBin { index: 1 })
    ));
}

#[test]
fn table_errors_f64() {
    table_errors::<f64>();
}

// ---------------------------------------------------------------------------------------------
// WeightedReservoir

const WEIGHTS: [f64; 8] = [1.0, 0.0, 3.0, 0.5, 2.0, 0.0, 7.0, 1.5];

/// One reservoir over `WEIGHTS[range]`, driven by `rng`.
fn stream<F: Float>(
    range: core::ops::Range<usize>,
    rng: &mut Pcg32,
) -> WeightedReservoir<usize, F> {
    let mut reservoir = WeightedReservoir::new();
    for k in range {
        reservoir.add(k, f(WEIGHTS[k]), rng.uniform()).unwrap();
    }
    reservoir
}

fn check_selected<F: Float>(reservoir: &WeightedReservoir<usize, F>) -> usize {
    let &k = reservoir.selected().expect("a positive weight was offered");
    // The #250 regression, on every draw: the held weight is the held item's own weight.
    assert_eq!(reservoir.selected_weight(), f::<F>(WEIGHTS[k]));
    let total: f64 = WEIGHTS.iter().map(|&w| f::<F>(w).into_f64()).sum();
    assert_eq!(reservoir.weight_sum(), total);
    assert_eq!(
        reservoir.selected_probability(),
        F::from_f64(f::<F>(WEIGHTS[k]).into_f64() / total)
    );
    assert_eq!(reservoir.count(), WEIGHTS.len() as u64);
    k
}

fn reservoir_frequencies<F: Float>(seed: u64) {
    let total: f64 = WEIGHTS.iter().sum();
    let probabilities: Vec<f64> = WEIGHTS.iter().map(|w| w / total).collect();
    let trials = 20_000;
    let mut rng = Pcg32::new(seed, 250);
    // One stream; two merged halves; three merged pieces, merged in a tree.
    let mut single = [0u64; 8];
    let mut halves = [0u64; 8];
    let mut tree = [0u64; 8];
    for _ in 0..trials {
        single[check_selected(&stream::<F>(0..8, &mut rng))] += 1;

        let mut left = stream::<F>(0..3, &mut rng);
        left.merge(stream(3..8, &mut rng), rng.uniform()).unwrap();
        halves[check_selected(&left)] += 1;

        let mut a = stream::<F>(0..2, &mut rng);
        let mut b = stream::<F>(2..5, &mut rng);
        b.merge(stream(5..8, &mut rng), rng.uniform()).unwrap();
        // Merging into an empty reservoir, and merging an empty one, change nothing.
        let mut empty = WeightedReservoir::<usize, F>::new();
        empty.merge(b, rng.uniform()).unwrap();
        empty
            .merge(WeightedReservoir::new(), rng.uniform())
            .unwrap();
        a.merge(empty, rng.uniform()).unwrap();
        tree[check_selected(&a)] += 1;
    }
    for (name, counts) in [("single", single), ("halves", halves), ("tree", tree)] {
        assert_chi2(
            &format!("reservoir {name} [{}]", F::NAME),
            &counts,
            &probabilities,
        );
    }
    // The merged and single-stream counts against each other (homogeneity, 5 dof): the same
    // distribution, without reference to the weights.
    let (mut statistic, mut dof) = (0.0, 0usize);
    for k in 0..8 {
        let (a, b) = (single[k] as f64, halves[k] as f64);
        if a + b > 0.0 {
            statistic += (a - b).powi(2) / (a + b);
            dof += 1;
        }
    }
    let critical = chi2_critical(dof - 1);
    assert!(
        statistic <= critical,
        "single vs halves: {statistic} > {critical}"
    );
}

#[test]
fn reservoir_frequencies_f32() {
    reservoir_frequencies::<f32>(7);
}

#[test]
fn reservoir_frequencies_f64() {
    reservoir_frequencies::<f64>(8);
}

/// pbrt-v4 issue #250: its merge went through `Add(other.reservoir, other.weightSum)`, which set
/// the held item's weight to the other reservoir's *weight sum*.
fn merge_keeps_the_selected_weight<F: Float>() {
    let mut a = WeightedReservoir::<char, F>::new();
    a.add('a', F::ONE, F::ZERO).unwrap();
    let mut b = WeightedReservoir::<char, F>::new();
    b.add('b', F::TWO, F::ZERO).unwrap();
    b.add('c', f(6.0), F::ZERO).unwrap(); // 0 < 6/8: taken
    assert_eq!(
        (b.selected(), b.selected_weight(), b.weight_sum()),
        (Some(&'c'), f(6.0), 8.0)
    );
    assert!(a.merge(b, F::ZERO).unwrap()); // 0 < 8/9: b's item taken
    assert_eq!(a.selected(), Some(&'c'));
    assert_eq!(a.selected_weight(), f(6.0), "pbrt-v4 #250 would give 8");
    assert_eq!(a.weight_sum(), 9.0);
    assert_eq!(a.selected_probability(), F::from_f64(6.0 / 9.0));
    assert_eq!(a.count(), 3);
    // And when the merge keeps its own item, the weight stays too.
    let mut c = WeightedReservoir::<char, F>::new();
    c.add('d', f(5.0), F::ZERO).unwrap();
    let mut d = WeightedReservoir::<char, F>::new();
    d.add('e', F::ONE, F::ZERO).unwrap();
    assert!(!c.merge(d, F::HALF).unwrap()); // 0.5 ≥ 1/6: kept
    assert_eq!((c.selected(), c.selected_weight()), (Some(&'d'), f(5.0)));
    assert_eq!(c.into_selected(), Some(('d', f(5.0))));
}

#[test]
fn merge_keeps_the_selected_weight_f32() {
    merge_keeps_the_selected_weight::<f32>();
}

#[test]
fn merge_keeps_the_selected_weight_f64() {
    merge_keeps_the_selected_weight::<f64>();
}

fn reservoir_edges_and_errors<F: Float>() {
    let mut r = WeightedReservoir::<u8, F>::default();
    assert_eq!(
        (
            r.selected(),
            r.selected_weight(),
            r.weight_sum(),
            r.selected_probability()
        ),
        (None, F::ZERO, 0.0, F::ZERO)
    );
    // Zero weights are counted and never taken, whatever u.
    assert!(!r.add(0, F::ZERO, F::ZERO).unwrap());
    assert!(!r.add(1, -F::ZERO, F::ZERO).unwrap());
    assert!(!r.has_selected() && r.count() == 2);
    // The first positive weight is taken at the top uniform too.
    assert!(
        r.add(2, F::min_positive_value(), F::ONE_MINUS_EPSILON)
            .unwrap()
    );
    assert_eq!(r.selected_probability(), F::ONE);
    // `u < share`, strictly: an item with half the sum is taken on [0, ½) only.
    let mut twin = r;
    assert!(
        twin.add(3, F::min_positive_value(), F::HALF.next_down())
            .unwrap()
    );
    assert!(!r.add(3, F::min_positive_value(), F::HALF).unwrap());
    assert_eq!(r.selected_probability(), F::HALF);
    let before = r;
    for bad in [-F::ONE, F::nan(), F::infinity(), F::neg_infinity()] {
        let error = r.add(9, bad, F::ZERO).unwrap_err();
        assert!(matches!(
            error,
            InversionError::InvalidWeight { index: 4, value }
                if value == bad.into_f64() || value.is_nan() && bad.is_nan()
        ));
        assert!(error.to_string().contains("item 4"), "{error}");
        assert_eq!(r, before, "unchanged on error");
    }
}

#[test]
fn reservoir_edges_and_errors_f32() {
    reservoir_edges_and_errors::<f32>();
}

#[test]
fn reservoir_edges_and_errors_f64() {
    reservoir_edges_and_errors::<f64>();
    let mut r = WeightedReservoir::<u8, f64>::new();
    r.add(0, f64::MAX, 0.5).unwrap();
    let before = r;
    assert_eq!(
        r.add(1, f64::MAX, 0.5),
        Err(InversionError::SumOverflow { entries: 2 })
    );
    assert_eq!(
        r.merge(before, 0.5),
        Err(InversionError::SumOverflow { entries: 2 })
    );
    assert_eq!(r, before);
}

// ---------------------------------------------------------------------------------------------
// ConditionalBilinear2D

/// Three 4×3 slices over [−1, 2] × [0, 1] at θ ∈ {0, 0.5, 2}, with zero rows, columns and cells
/// that differ between slices.
const SLICES: [[f64; 12]; 3] = [
    [
        0.0, 1.0, 2.0, 1.0, //
        0.0, 0.0, 0.0, 0.0, //
        0.0, 3.0, 0.5, 4.0,
    ],
    [
        1.0, 1.0, 1.0, 1.0, //
        1.0, 1.0, 1.0, 1.0, //
        1.0, 1.0, 1.0, 1.0,
    ],
    [
        0.0, 0.0, 0.0, 9.0, //
        0.0, 0.0, 0.0, 1.0, //
        2.0, 0.0, 0.0, 0.0,
    ],
];
const THETAS: [f64; 3] = [0.0, 0.5, 2.0];
const SLICE_MIN: [f64; 2] = [-1.0, 0.0];
const SLICE_MAX: [f64; 2] = [2.0, 1.0];

fn conditional<F: Float>() -> ConditionalBilinear2D<F, 1> {
    let values: Vec<F> = SLICES.iter().flat_map(|s| fs::<F>(s)).collect();
    ConditionalBilinear2D::new(
        &values,
        4,
        3,
        SLICE_MIN.map(f),
        SLICE_MAX.map(f),
        [&fs::<F>(&THETAS)],
    )
    .unwrap()
}

fn slice_table<F: Float>(k: usize) -> PiecewiseBilinear2D<F> {
    PiecewiseBilinear2D::new(&fs(&SLICES[k]), 4, 3, SLICE_MIN.map(f), SLICE_MAX.map(f)).unwrap()
}

/// At a tabulated θ the family is that slice's PiecewiseBilinear2D (normalized differently,
/// so allow a few ulps); between, its pdf is the blend of the two slices' pdfs.
fn conditional_matches_its_slices<F: Float>() {
    let family = conditional::<F>();
    assert_eq!(
        (family.columns(), family.rows(), family.slice_count()),
        (4, 3, 3)
    );
    // Compared through the other's inverse, |table.invert(slice.sample(u)) − u| in ε: where
    // a segment of tiny mass is reached at u ≈ 1 the samples themselves are ill-conditioned.
    let mut worst = 0.0f64;
    for (k, &theta) in THETAS.iter().enumerate() {
        let (slice, table) = (family.at([f(theta)]), slice_table::<F>(k));
        for u in uniform_grid_2d::<F>() {
            let p = slice.sample(u);
            let back = table.invert(p);
            assert_eq!(slice.pdf(p) > F::ZERO, table.pdf(p) > F::ZERO);
            for c in 0..2 {
                let e = (back[c].into_f64() - u[c].into_f64()).abs() / F::epsilon().into_f64();
                worst = worst.max(e);
            }
        }
    }
    println!(
        "ConditionalBilinear2D at tabulated θ, inverted by PiecewiseBilinear2D [{}]: ≤ {worst:.2} ε",
        F::NAME
    );
    assert!(worst <= 8.0, "{worst}");
    // Clamped outside the range, NaN to the lower end.
    let below = family.at([f(-5.0)]).sample([F::HALF, F::HALF]);
    assert_eq!(below, family.at([F::ZERO]).sample([F::HALF, F::HALF]));
    assert_eq!(family.at([F::nan()]).sample([F::HALF, F::HALF]), below);
    let above = family.at([f(7.0)]).sample([F::HALF, F::HALF]);
    assert_eq!(above, family.at([F::TWO]).sample([F::HALF, F::HALF]));
    // Between: λ = 0.3 of the way from θ = 0.5 to 2.
    let theta = 0.5 + 0.3 * 1.5;
    let blend = family.at([F::from_f64(theta)]);
    let lambda = (F::from_f64(theta).into_f64() - 0.5) / 1.5;
    let (a, b) = (slice_table::<F>(1), slice_table::<F>(2));
    for u in uniform_grid_2d::<F>().into_iter().step_by(7) {
        let p = blend.sample(u);
        let expected = (1.0 - lambda) * a.pdf(p).into_f64() + lambda * b.pdf(p).into_f64();
        let got = blend.pdf(p).into_f64();
        assert!(
            (got - expected).abs() <= 16.0 * F::epsilon().into_f64() * expected,
            "[{}] pdf {got} vs blend {expected}",
            F::NAME
        );
    }
}

#[test]
fn conditional_matches_its_slices_f32() {
    conditional_matches_its_slices::<f32>();
}

#[test]
fn conditional_matches_its_slices_f64() {
    conditional_matches_its_slices::<f64>();
}

fn conditional_invariants<F: Float>() {
    let family = conditional::<F>();
    let domain = (
        SLICE_MIN.map(|v| f::<F>(v).into_f64()),
        SLICE_MAX.map(|v| f::<F>(v).into_f64()),
    );
    for theta in [0.0, 0.2, 0.5, 1.1, 2.0] {
        let slice = family.at([f(theta)]);
        let name = format!("ConditionalBilinear2D θ = {theta}");
        check_2d(
            &name,
            &slice,
            domain,
            table_marginal(&slice, 4, domain),
            8.0,
        );
        let integral = integrate_2d(|x, y| slice.pdf(F::Vec2::new(x, y)), domain, [120, 80]);
        let tolerance = if F::MANTISSA_DIGITS == 24 {
            1e-5
        } else {
            1e-12
        };
        assert!(
            (integral - 1.0).abs() <= tolerance,
            "{name} [{}]: ∫pdf = {integral}",
            F::NAME
        );
    }
}

#[test]
fn conditional_invariants_f32() {
    conditional_invariants::<f32>();
}

#[test]
fn conditional_invariants_f64() {
    conditional_invariants::<f64>();
}

/// χ² over the cells at an interpolated θ: each cell's probability is the blend of the two
/// slices' cell probabilities.
fn conditional_chi2<F: Float>(seed: u64) {
    let family = conditional::<F>();
    let theta = F::from_f64(1.1);
    let lambda = (theta.into_f64() - 0.5) / 1.5;
    let slice = family.at([theta]);
    let cell_probabilities = |values: &[f64; 12]| -> Vec<f64> {
        let node = |i: usize, j: usize| values[j * 4 + i];
        let corner_sum =
            |i: usize, j: usize| node(i, j) + node(i + 1, j) + node(i, j + 1) + node(i + 1, j + 1);
        let total: f64 = (0..6).map(|k| corner_sum(k % 3, k / 3)).sum();
        (0..6).map(|k| corner_sum(k % 3, k / 3) / total).collect()
    };
    let (a, b) = (
        cell_probabilities(&SLICES[1]),
        cell_probabilities(&SLICES[2]),
    );
    let probabilities: Vec<f64> = a
        .iter()
        .zip(&b)
        .map(|(a, b)| (1.0 - lambda) * a + lambda * b)
        .collect();
    let mut rng = Pcg32::new(seed, 1500);
    let mut counts = vec![0u64; 6];
    for _ in 0..20_000 {
        let p = slice.sample(rng.uniform_2d());
        let i = (((p.x().into_f64() + 1.0) / 1.0) as usize).min(2);
        let j = ((p.y().into_f64() / 0.5) as usize).min(1);
        counts[j * 3 + i] += 1;
    }
    assert_chi2(
        &format!("ConditionalBilinear2D χ² [{}]", F::NAME),
        &counts,
        &probabilities,
    );
}

#[test]
fn conditional_frequencies_match_the_blend() {
    conditional_chi2::<f32>(31);
    conditional_chi2::<f64>(32);
}

/// Two parameters (2 × 2 slices): the blend at (θ₀, θ₁) is the bilinear blend of the four.
fn conditional_two_parameters<F: Float>() {
    let slices = [
        [1.0, 2.0, 3.0, 4.0],
        [0.0, 1.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0],
        [5.0, 5.0, 5.0, 5.0],
    ];
    let values: Vec<F> = slices.iter().flat_map(|s| fs::<F>(s)).collect();
    let family = ConditionalBilinear2D::<F, 2>::new(
        &values,
        2,
        2,
        [F::ZERO; 2],
        [F::ONE; 2],
        [&fs::<F>(&[0.0, 1.0]), &fs::<F>(&[10.0, 20.0])],
    )
    .unwrap();
    let (t0, t1) = (0.25, 0.6);
    let slice = family.at([f(t0), f(10.0 + 10.0 * t1)]);
    let t1 = (f::<F>(10.0 + 10.0 * t1).into_f64() - 10.0) / 10.0;
    let t0 = f::<F>(t0).into_f64();
    // Slice index = 2·index₀ + index₁ (the last axis fastest).
    let weights = [
        (1.0 - t0) * (1.0 - t1),
        (1.0 - t0) * t1,
        t0 * (1.0 - t1),
        t0 * t1,
    ];
    let bilinears: Vec<Bilinear<F>> = slices
        .iter()
        .map(|c| Bilinear::new(c.map(f)).unwrap())
        .collect();
    let domain = ([0.0; 2], [1.0; 2]);
    check_2d(
        "ConditionalBilinear2D<2>",
        &slice,
        domain,
        table_marginal(&slice, 2, domain),
        8.0,
    );
    for u in uniform_grid_2d::<F>().into_iter().step_by(5) {
        let p = slice.sample(u);
        let expected: f64 = weights
            .iter()
            .zip(&bilinears)
            .map(|(w, b)| w * b.pdf(p).into_f64())
            .sum();
        let got = slice.pdf(p).into_f64();
        assert!(
            (got - expected).abs() <= 16.0 * F::epsilon().into_f64() * expected,
            "[{}] {got} vs {expected}",
            F::NAME
        );
    }
}

#[test]
fn conditional_two_parameters_f32() {
    conditional_two_parameters::<f32>();
}

#[test]
fn conditional_two_parameters_f64() {
    conditional_two_parameters::<f64>();
}

fn conditional_errors<F: Float>() {
    let ones = vec![F::ONE; 8];
    let (lo, hi) = ([F::ZERO; 2], [F::ONE; 2]);
    let two = fs::<F>(&[0.0, 1.0]);
    let new1 = |v: &[F], axis: &[F]| ConditionalBilinear2D::<F, 1>::new(v, 2, 2, lo, hi, [axis]);
    assert!(new1(&ones, &two).is_ok());
    assert_eq!(
        new1(&ones, &[]),
        Err(InversionError::TooFewEntries {
            minimum: 1,
            found: 0
        })
    );
    assert_eq!(
        new1(&ones, &fs(&[1.0, 1.0])),
        Err(InversionError::InvalidConditionalParameter {
            axis: 0,
            index: 1,
            value: 1.0
        })
    );
    assert!(matches!(
        new1(&ones, &[F::nan(), F::ONE]),
        Err(InversionError::InvalidConditionalParameter {
            axis: 0,
            index: 0,
            ..
        })
    ));
    assert_eq!(
        new1(&ones[..7], &two),
        Err(InversionError::LengthMismatch {
            expected: 8,
            found: 7
        })
    );
    let mut bad = ones.clone();
    bad[6] = -F::ONE;
    assert_eq!(
        new1(&bad, &two),
        Err(InversionError::InvalidEntry {
            index: 6,
            value: -1.0
        })
    );
    let mut zero_slice = ones.clone();
    zero_slice[4..].fill(F::ZERO);
    assert_eq!(
        new1(&zero_slice, &two),
        Err(InversionError::ZeroSlice { slice: 1 })
    );
    assert_eq!(
        ConditionalBilinear2D::<F, 4>::new(&ones, 2, 2, lo, hi, [&two[..1]; 4]),
        Err(InversionError::InvalidParameter {
            name: "P",
            value: 4.0,
            requirement: "at most 3 conditional parameters",
        })
    );
    // P = 0 is a single PiecewiseBilinear2D.
    let plain = ConditionalBilinear2D::<F, 0>::new(&ones[..4], 2, 2, lo, hi, []).unwrap();
    assert_eq!(plain.at([]).pdf(F::Vec2::new(F::HALF, F::HALF)), F::ONE);
    assert!(
        InversionError::ZeroSlice { slice: 3 }
            .to_string()
            .contains("slice 3")
    );
}

#[test]
fn conditional_errors_f32() {
    conditional_errors::<f32>();
}

#[test]
fn conditional_errors_f64() {
    conditional_errors::<f64>();
}

// ---------------------------------------------------------------------------------------------
// f32 against f64, and steps back

/// The f32 samplers against the f64 ones with the same (f32-exact) parameters, rounded to f32:
/// the largest distance in f32 ulps, skipping f32 samples whose pdf is subnormal (moved off an
/// underflowing corner, see `check_2d`).
#[test]
fn f32_samples_agree_with_f64() {
    let ulps = |a: f32, b: f64| mc_core::ulp::ulp_distance(a, b as f32);
    // Irregular, with its steps back between adjacent f32 uniforms.
    let (mut worst, mut steps_back) = (0u64, 0u64);
    for (c32, c64) in irregular_cases::<f32>()
        .iter()
        .zip(irregular_cases::<f64>())
    {
        let (s32, s64) = (c32.sampler.as_ref(), c64.sampler.as_ref());
        for u in uniform_grid::<f32>().into_iter().step_by(3) {
            let x = s32.sample(u);
            if s32.pdf(x) >= f32::MIN_POSITIVE {
                worst = worst.max(ulps(x, s64.sample(u as f64)));
            }
            let (x, next) = (
                s32.sample(u),
                s32.sample(u.next_up().min(f32::ONE_MINUS_EPSILON)),
            );
            if next < x {
                steps_back = steps_back.max(mc_core::ulp::ulp_distance(x, next));
            }
        }
    }
    println!(
        "IrregularPiecewiseLinear1D f32 vs f64: ≤ {worst} ulps; steps back ≤ {steps_back} ulps"
    );
    assert!(
        worst <= 1 && steps_back == 0,
        "{worst} ulps, {steps_back} back"
    );
    // The 2D samplers.
    let mut report = Vec::new();
    for corners in CORNER_SETS {
        let (b32, b64) = (
            Bilinear::<f32>::new(corners.map(f)).unwrap(),
            Bilinear::<f64>::new(corners.map(f)).unwrap(),
        );
        report.push(("Bilinear", agreement_2d(&b32, &b64)));
    }
    for t in &TABLES {
        report.push((
            "PiecewiseBilinear2D",
            agreement_2d(&build::<f32>(t), &build::<f64>(t)),
        ));
    }
    let (c32, c64) = (conditional::<f32>(), conditional::<f64>());
    for theta in [0.2f32, 1.1] {
        let (s32, s64) = (c32.at([theta]), c64.at([f64::from(theta)]));
        report.push(("ConditionalBilinear2D", agreement_2d(&s32, &s64)));
    }
    for name in ["Bilinear", "PiecewiseBilinear2D", "ConditionalBilinear2D"] {
        let (ulps, back) = report
            .iter()
            .filter(|(n, _)| *n == name)
            .fold((0u64, 0.0f64), |(a, b), (_, (u, e))| (a.max(*u), b.max(*e)));
        println!(
            "{name} f32 vs f64: ≤ {ulps} ulps; f64 inverse of the f32 sample ≤ {back:.3} ε_f32 from u"
        );
        // Rounding the sample to f32 alone moves the CDF by p·ulp(x)/2, several ε_f32 on a
        // wide domain such as [−67.4, −1.19].
        assert!(back <= 4.0, "{name}: {back} ε");
    }
}

/// The largest ulp distance per coordinate between the f32 sample and the f64 one rounded to
/// f32, and the largest `|invert₆₄(sample₃₂(u)) − u|` in f32 ε (asserted: where the sample
/// depends steeply on the rounded y, or lies near 0 of a domain like [−1, 2], ulps of x say
/// little). Samples whose f32 pdf is subnormal are skipped (moved, see `check_2d`).
fn agreement_2d<S32, S64>(s32: &S32, s64: &S64) -> (u64, f64)
where
    S32: Sampler<f32, Uniform = [f32; 2], Point = <f32 as Float>::Vec2>,
    S64: Sampler<f64, Uniform = [f64; 2], Point = <f64 as Float>::Vec2>,
{
    let (mut ulps, mut back) = (0u64, 0.0f64);
    for u in uniform_grid_2d::<f32>() {
        let p = s32.sample(u);
        if s32.pdf(p) < f32::MIN_POSITIVE {
            continue;
        }
        let q = s64.sample(u.map(f64::from));
        ulps = ulps
            .max(mc_core::ulp::ulp_distance(p.x, q.x as f32))
            .max(mc_core::ulp::ulp_distance(p.y, q.y as f32));
        let v = s64.invert(<f64 as Float>::Vec2::new(f64::from(p.x), f64::from(p.y)));
        for k in 0..2 {
            back = back.max((v[k] - f64::from(u[k])).abs() / f64::from(f32::EPSILON));
        }
    }
    (ulps, back)
}

// ---------------------------------------------------------------------------------------------
// Random tables

/// Random tables from a fixed seed: 40 irregular ones (2–40 nodes at offsets up to ±10³, gaps
/// from 10⁻⁶ to 10 — down to one f32 ulp —, a third of the values zero, the rest spanning
/// 10⁻⁶ … 10⁶), each checked at 303 uniforms, edges included; and 6 node grids (2–9 × 2–9 nodes,
/// the same values) through `check_2d`.
fn random_tables<F: Float>(seed: u64) {
    let mut rng = Pcg32::new(seed, 7);
    let value = |rng: &mut Pcg32| -> f64 {
        if rng.uniform::<f64>() < 1.0 / 3.0 {
            0.0
        } else {
            10f64.powf(12.0 * rng.uniform::<f64>() - 6.0)
        }
    };
    let mut us: Vec<F> = (0..300).map(|_| rng.uniform()).collect();
    us.extend([F::ZERO, F::ONE_MINUS_EPSILON, F::min_positive_value()]);
    for case in 0..40 {
        let n = 2 + (rng.next_u32() % 39) as usize;
        // Positions built in f32, so that they are the same in both precisions.
        let mut x = (2e3 * rng.uniform::<f64>() - 1e3) as f32;
        let mut positions = Vec::with_capacity(n);
        for _ in 0..n {
            positions.push(F::from_f32(x));
            let next = (f64::from(x) + 10f64.powf(7.0 * rng.uniform::<f64>() - 6.0)) as f32;
            x = if next > x { next } else { x.next_up() };
        }
        let mut values: Vec<F> = (0..n).map(|_| f(value(&mut rng))).collect();
        if values.iter().all(|&v| v == F::ZERO) {
            values[0] = F::ONE;
        }
        let sampler = match IrregularPiecewiseLinear1D::new(&positions, &values) {
            Ok(s) => s,
            // Only a typed refusal is acceptable (a segment F cannot resolve).
            Err(InversionError::UnrepresentableBin { .. }) => continue,
            Err(e) => panic!("irregular case {case} [{}]: {e}", F::NAME),
        };
        let (lo, hi) = sampler.support();
        for &u in &us {
            let x = sampler.sample(u);
            let pdf = sampler.pdf(x);
            assert!(x.is_finite() && lo <= x && x <= hi && pdf > F::ZERO && pdf.is_finite());
            assert_eq!(sampler.sample_with_pdf(u), (x, pdf));
            // Round trip against the resolution of x: in a segment one or two ulps wide the
            // density can change by 10¹⁰ across one ulp, so take the largest of its
            // neighbours' densities.
            let back = sampler.invert(x);
            assert!(back >= F::ZERO && back < F::ONE);
            let density = [x.next_down(), x, x.next_up()]
                .iter()
                .map(|&y| sampler.pdf(y).into_f64())
                .fold(0.0, f64::max);
            let resolution = F::epsilon().into_f64() + density * spacing(x);
            let error = (back.into_f64() - u.into_f64()).abs() / resolution;
            assert!(
                error <= 4.0,
                "irregular case {case} [{}] at u = {u:e}: {error}",
                F::NAME
            );
        }
    }
    for case in 0..6 {
        let (columns, rows) = (
            2 + (rng.next_u32() % 8) as usize,
            2 + (rng.next_u32() % 8) as usize,
        );
        let mut values: Vec<F> = (0..columns * rows).map(|_| f(value(&mut rng))).collect();
        if values.iter().all(|&v| v == F::ZERO) {
            values[0] = F::ONE;
        }
        let lo = [
            f(-10.0 * rng.uniform::<f64>()),
            f(100.0 * rng.uniform::<f64>()),
        ];
        let hi = [lo[0] + f(1.0 + rng.uniform::<f64>()), lo[1] + f(0.5)];
        let table = PiecewiseBilinear2D::<F>::new(&values, columns, rows, lo, hi)
            .unwrap_or_else(|e| panic!("2D case {case} [{}]: {e}", F::NAME));
        let domain = (lo.map(|v| v.into_f64()), hi.map(|v| v.into_f64()));
        let name = format!("random {columns}×{rows} table {case}");
        check_2d(
            &name,
            &table,
            domain,
            table_marginal(&table, columns, domain),
            8.0,
        );
    }
}

#[test]
fn random_tables_f32() {
    random_tables::<f32>(2026);
}

#[test]
fn random_tables_f64() {
    random_tables::<f64>(2027);
}
