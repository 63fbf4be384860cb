//! Extreme parameters of the normal family, the logistics and the irregular and bilinear
//! tables: σ from 10⁻³⁰⁰ to 10³⁰⁰, scales at both ends of `F`, positions one ulp apart, values
//! over 12 decades, and the tables a constructor must refuse (negative or NaN values, all
//! zeros) with a typed error.

use mc_inversion::{
    Bilinear, InversionError, IrregularPiecewiseLinear1D, LogNormal, Logistic, Normal,
    PiecewiseBilinear2D, StandardNormal, TrimmedLogistic,
};

use super::lights::square_axis;
use super::*;

/// Scale parameters from the smallest subnormal to the largest finite value, the brief's
/// 10⁻³⁰⁰ and 10³⁰⁰ among them (infinite or zero in f32: refused there), and invalid ones.
fn scales<F: Float>() -> Vec<F> {
    let mut v = scalars::<F>();
    v.extend(
        [1e-300, 1e-100, 1e100, 1e300]
            .iter()
            .map(|&x| F::from_f64(x)),
    );
    v
}

/// [`continuous_fault`]'s invariants, except that a zero density is allowed where the exact
/// density at the quantile of `u` is below the smallest positive `F` (ln of it given by
/// `ln_density(u)`): the documented underflow of the deep tails (Normal with σ > 1 below
/// u ≈ 10⁻³⁰⁰ in f64, and in f32 already at u = 0 for σ ≳ 0.03). A zero density anywhere
/// else, e.g. where the sample's rounding moved it out of a narrow distribution, is a fault.
fn tail_fault<F: Float, S: ContinuousSampler<F>>(
    s: &S,
    us: &[F],
    ln_density: impl Fn(f64) -> f64,
) -> Option<String> {
    let (lo, hi) = s.support();
    let ln_smallest = (F::min_positive_value() * F::epsilon()).into_f64().ln();
    let mut previous = F::neg_infinity();
    for &u in us {
        let (x, p) = s.sample_with_pdf(u);
        if !(x.is_finite() && lo <= x && x <= hi) {
            return Some(format!("sample({u:e}) = {x:e} outside [{lo:e}, {hi:e}]"));
        }
        let underflows = ln_density(u.into_f64()) < ln_smallest + 1.0;
        if !(p.is_finite() && (p > F::ZERO || (p == F::ZERO && underflows))) {
            return Some(format!(
                "pdf at sample({u:e}) = {x:e} is {p:e} (exact ln density {:.1})",
                ln_density(u.into_f64())
            ));
        }
        if !(s.sample(u) == x && s.pdf(x) == p) {
            return Some(format!(
                "sample_with_pdf({u:e}) disagrees with (sample, pdf)"
            ));
        }
        let back = s.invert(x);
        if !(back >= F::ZERO && back < F::ONE) {
            return Some(format!("invert(sample({u:e})) = {back:e}"));
        }
        if x < previous {
            return Some(format!("not monotone at u = {u:e}: {x:e} < {previous:e}"));
        }
        previous = x;
    }
    None
}

/// The standard normal quantile of `u` in f64, with `u = 0` read as the smallest positive `F`
/// (as the samplers read it).
fn standard_quantile<F: Float>(u: f64) -> f64 {
    let smallest = (F::min_positive_value() * F::epsilon()).into_f64();
    Sampler::<f64>::sample(&StandardNormal, u.max(smallest))
}

/// ln of the standard normal density at z.
fn ln_phi(z: f64) -> f64 {
    -0.5 * z * z - 0.5 * (2.0 * std::f64::consts::PI).ln()
}

/// The standard logistic quantile of `u` (`u = 0` as the smallest positive `F`) and ln of the
/// standard logistic density there.
fn ln_logistic_density_at<F: Float>(u: f64) -> f64 {
    let smallest = (F::min_positive_value() * F::epsilon()).into_f64();
    let w = u.max(smallest).min(1.0 - u);
    let z = (w / (1.0 - w)).ln().abs();
    -z - 2.0 * (-z).exp().ln_1p()
}

/// The first broken invariant of a sampler on the unit square over `axis²`: a point in
/// `[0, 1]²` with a positive finite density equal to `pdf(sample)`, an inverse in `[0, 1)²`.
fn planar_fault<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec2>>(
    s: &S,
    axis: &[F],
) -> Option<String> {
    for &a in axis {
        for &b in axis {
            let (p, density) = s.sample_with_pdf([a, b]);
            let [x, y] = p.to_array();
            if !(x >= F::ZERO && x <= F::ONE && y >= F::ZERO && y <= F::ONE) {
                return Some(format!("sample({a:e}, {b:e}) = ({x:e}, {y:e})"));
            }
            if !(density.is_finite() && density > F::ZERO && s.pdf(p) == density) {
                return Some(format!(
                    "sample({a:e}, {b:e}): pdf {density:e}, pdf(sample) {:e}",
                    s.pdf(p)
                ));
            }
            let back = s.invert(p);
            if !(back.iter().all(|&c| c >= F::ZERO && c < F::ONE)) {
                return Some(format!("sample({a:e}, {b:e}): invert = {back:?}"));
            }
        }
    }
    None
}

/// Counts constructions that should have been refused with a typed error.
struct Refusals {
    subject: String,
    tried: u64,
    accepted: Vec<String>,
}

impl Refusals {
    fn check<T>(&mut self, label: &str, built: Result<T, InversionError>) {
        self.tried += 1;
        if built.is_ok() {
            self.accepted.push(label.to_string());
        }
    }

    fn finish(self, report: &mut Report) {
        report.add(
            "extreme",
            self.subject,
            "refused with a typed InversionError",
            if self.accepted.is_empty() {
                "ok".to_string()
            } else {
                format!("{} accepted", self.accepted.len())
            },
            self.accepted.first().cloned().unwrap_or_default(),
            "holds",
            self.tried,
            self.accepted.len() as u64,
        );
    }
}

pub(super) fn distributions<F: Float>(report: &mut Report) {
    let us = uniforms::<F>();
    let axis = square_axis::<F>();
    let means: Vec<F> = [0.0, -3.0, 1e30, 1e300, -1e300]
        .iter()
        .map(|&m| F::from_f64(m))
        .chain([F::nan(), F::infinity()])
        .collect();

    let mut family = Family::new(format!("Normal σ 1e-300 .. 1e300 × means [{}]", F::NAME));
    for sigma in scales::<F>() {
        for &mean in &means {
            family.try_one(
                &format!("μ {mean:e}, σ {sigma:e}"),
                || Normal::new(mean, sigma),
                |s| {
                    let ln_sigma = sigma.into_f64().ln();
                    tail_fault(s, &us, |u| ln_phi(standard_quantile::<F>(u)) - ln_sigma)
                },
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!("LogNormal μ × σ at the ends of F [{}]", F::NAME));
    for sigma in scales::<F>() {
        for mu in [0.0, 1.0, -80.0, 80.0, 700.0, -700.0, 1e10] {
            let mu = F::from_f64(mu);
            family.try_one(
                &format!("μ {mu:e}, σ {sigma:e}"),
                || LogNormal::new(mu, sigma),
                |s| {
                    let (mu, sigma) = (mu.into_f64(), sigma.into_f64());
                    tail_fault(s, &us, |u| {
                        let z = standard_quantile::<F>(u);
                        // ln p = ln φ(z) − ln σ − ln x, with ln x = μ + σz.
                        ln_phi(z) - sigma.ln() - (mu + sigma * z)
                    })
                },
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!("Logistic scales × means [{}]", F::NAME));
    for scale in scales::<F>() {
        for &mean in &means {
            family.try_one(
                &format!("μ {mean:e}, s {scale:e}"),
                || Logistic::new(mean, scale),
                |s| {
                    let ln_scale = scale.into_f64().ln();
                    tail_fault(s, &us, |u| ln_logistic_density_at::<F>(u) - ln_scale)
                },
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!(
        "TrimmedLogistic scales × intervals (narrow, wide, far in a tail) [{}]",
        F::NAME
    ));
    let pi = std::f64::consts::PI;
    let intervals: [(f64, f64); 8] = [
        (-pi, pi),
        (-1e-10, 1e-10),
        (0.0, 1.0),
        (100.0, 200.0),
        (-1e30, 1e30),
        (1.0, 1.0),
        (2.0, 1.0),
        (f64::NEG_INFINITY, 0.0),
    ];
    for scale in scales::<F>() {
        for (a, b) in intervals {
            let (a, b) = (F::from_f64(a), F::from_f64(b));
            family.try_one(
                &format!("s {scale:e} on [{a:e}, {b:e}]"),
                || TrimmedLogistic::new(scale, a, b),
                |s| continuous_fault(s, &us),
            );
        }
    }
    family.finish(report);

    // Irregular tables: positions one ulp apart, values over 12 decades, zeros.
    let mut family = Family::new(format!(
        "IrregularPiecewiseLinear1D: one-ulp gaps, 12 decades, zeros [{}]",
        F::NAME
    ));
    let ulp_steps = |start: F, n: usize| -> Vec<F> {
        let mut x = start;
        (0..n)
            .map(|_| {
                let here = x;
                x = x.next_up();
                here
            })
            .collect()
    };
    let mut tables: Vec<(String, Vec<F>, Vec<F>)> = Vec::new();
    let decades: Vec<F> = (0..13).map(|k| F::from_f64(10f64.powi(k - 6))).collect();
    for start in [F::ZERO, F::ONE, F::from_f64(1e6), F::from_f64(-1e30)] {
        tables.push((
            format!("13 nodes one ulp apart from {start:e}, values 1e-6 .. 1e6"),
            ulp_steps(start, 13),
            decades.clone(),
        ));
        let mut positions = ulp_steps(start, 6);
        positions.push(start + F::ONE.max(start.abs()));
        let values: Vec<F> = [1e6, 1e-6, 0.0, 1e6, 0.0, 1.0, 1e-6]
            .iter()
            .map(|&v| F::from_f64(v))
            .collect();
        tables.push((
            format!("one-ulp gaps then one wide segment from {start:e}, zeros"),
            positions,
            values,
        ));
    }
    let spread: Vec<F> = (0..64)
        .map(|k| F::from_f64(10f64.powf(f64::from(k) * 0.3) - 1.0))
        .collect();
    let values: Vec<F> = (0..64)
        .map(|k| {
            F::from_f64(if k % 5 == 2 {
                0.0
            } else {
                10f64.powi((k * 7) % 13 - 6)
            })
        })
        .collect();
    tables.push((
        "64 nodes from 0 to 1e19, values 1e-6 .. 1e6 with zeros".into(),
        spread,
        values,
    ));
    tables.push((
        "one zero-valued end".into(),
        vec![F::ZERO, F::ONE],
        vec![F::ZERO, F::ONE],
    ));
    tables.push((
        "subnormal values".into(),
        vec![F::ZERO, F::ONE, F::from_f64(2.0)],
        vec![
            F::min_positive_value() * F::epsilon(),
            F::ZERO,
            F::min_positive_value(),
        ],
    ));
    for (label, positions, values) in &tables {
        family.try_one(
            label,
            || IrregularPiecewiseLinear1D::new(positions, values),
            |s| continuous_fault(s, &us),
        );
    }
    family.finish(report);

    let mut refusals = Refusals {
        subject: format!(
            "IrregularPiecewiseLinear1D, Bilinear, PiecewiseBilinear2D: bad tables [{}]",
            F::NAME
        ),
        tried: 0,
        accepted: Vec::new(),
    };
    let x3 = [F::ZERO, F::ONE, F::from_f64(2.0)];
    let f = F::from_f64;
    for (label, values) in [
        ("all zero", [F::ZERO; 3]),
        ("a negative value", [F::ONE, f(-1e-30), F::ONE]),
        ("−0 and zeros", [-F::ZERO, F::ZERO, F::ZERO]),
        ("NaN", [F::ONE, F::nan(), F::ONE]),
        ("+∞", [F::ONE, F::infinity(), F::ONE]),
    ] {
        refusals.check(
            &format!("irregular {label}"),
            IrregularPiecewiseLinear1D::new(&x3, &values),
        );
    }
    refusals.check(
        "irregular positions not increasing",
        IrregularPiecewiseLinear1D::new(&[F::ZERO, F::ONE, F::ONE], &[F::ONE; 3]),
    );
    refusals.check(
        "irregular NaN position",
        IrregularPiecewiseLinear1D::new(&[F::ZERO, F::nan(), F::ONE], &[F::ONE; 3]),
    );
    refusals.check(
        "irregular length mismatch",
        IrregularPiecewiseLinear1D::new(&x3, &[F::ONE; 2]),
    );
    refusals.check(
        "irregular one node",
        IrregularPiecewiseLinear1D::new(&[F::ZERO], &[F::ONE]),
    );
    for (label, corners) in [
        ("all zero", [F::ZERO; 4]),
        ("all −0", [-F::ZERO; 4]),
        ("a negative corner", [F::ONE, F::ONE, f(-1e-30), F::ONE]),
        ("NaN", [F::nan(), F::ONE, F::ONE, F::ONE]),
        ("+∞", [F::ONE, F::ONE, F::ONE, F::infinity()]),
    ] {
        refusals.check(&format!("Bilinear {label}"), Bilinear::new(corners));
    }
    for (label, values) in [
        ("all zero", vec![F::ZERO; 9]),
        ("a negative value", {
            let mut v = vec![F::ONE; 9];
            v[4] = f(-1.0);
            v
        }),
        ("NaN", {
            let mut v = vec![F::ONE; 9];
            v[8] = F::nan();
            v
        }),
    ] {
        refusals.check(
            &format!("PiecewiseBilinear2D {label}"),
            PiecewiseBilinear2D::new(&values, 3, 3, [F::ZERO; 2], [F::ONE; 2]),
        );
    }
    refusals.finish(report);

    let mut family = Family::new(format!(
        "Bilinear and PiecewiseBilinear2D: zeros, 12 decades, subnormal corners [{}]",
        F::NAME
    ));
    let tiny = F::min_positive_value() * F::epsilon();
    for corners in [
        [F::ONE; 4],
        [F::ZERO, F::ZERO, F::ZERO, F::ONE],
        [F::ONE, F::ZERO, F::ZERO, F::ZERO],
        [F::ZERO, F::ONE, F::ONE, F::ZERO],
        [f(1e-6), f(1e6), f(1.0), f(1e-6)],
        [tiny, F::ZERO, F::ZERO, F::ZERO],
        [F::max_value(); 4],
        [F::max_value(), F::ZERO, F::ZERO, tiny],
    ] {
        family.try_one(
            &format!("Bilinear {corners:?}"),
            || Bilinear::new(corners),
            |s| planar_fault(s, &axis),
        );
    }
    let decades: Vec<F> = (0..16)
        .map(|k| {
            f(if k % 6 == 1 {
                0.0
            } else {
                10f64.powi((k * 5) % 13 - 6)
            })
        })
        .collect();
    let mut single = vec![F::ZERO; 16];
    single[5] = F::ONE;
    let mut corner = vec![F::ZERO; 16];
    corner[15] = f(1e-30);
    for (label, values) in [
        ("4×4 nodes, 12 decades, zeros", decades),
        ("4×4 nodes, one positive inner node", single),
        ("4×4 nodes, one 1e-30 corner", corner),
    ] {
        family.try_one(
            label,
            || PiecewiseBilinear2D::new(&values, 4, 4, [F::ZERO; 2], [F::ONE; 2]),
            |s| planar_fault(s, &axis),
        );
    }
    family.finish(report);
}
