//! Extreme parameters: every constructor at the ends of its range, in f32 and f64.
//!
//! A constructor may refuse a parameter with its typed error; it must never panic, and what it
//! accepts must keep every invariant (finite, inside the support, positive finite density, no
//! zero-probability bin, inverse in `[0, 1)`, monotone) at the edge uniforms and on a grid.

use std::fmt::Debug;
use std::panic::{AssertUnwindSafe, catch_unwind};

use mc_core::{Float, Sampler, Vector2, Vector3};
use mc_hemisphere::{CosinePowerLobe, UniformCone};
use mc_inversion::{
    AliasTable, ContinuousSampler, DiscreteSampler, Exponential, Linear, PiecewiseConstant1D,
    PiecewiseConstant2D, PiecewiseLinear1D, Tent, TruncatedExponential,
};

use super::report::Report;

/// The first and last 4096 values of `[0, 1)` and the grid `k/4096`, sorted.
fn uniforms<F: Float>() -> Vec<F> {
    let mut us = Vec::new();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..4096 {
        us.push(lo);
        us.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    us.extend((0..4096).map(|k| F::from_f64(f64::from(k) / 4096.0)));
    us.extend((1..=60).map(|j| F::from_f64(2f64.powi(-j))));
    us.sort_by(|a, b| a.partial_cmp(b).expect("numbers"));
    us.dedup();
    us
}

/// The first broken invariant of a continuous sampler over `us`, if any.
///
/// `step_back` is the step back that monotonicity tolerates, in ε times the scale of the
/// domain (`max(|lo|, |x|)`): 0 for every sampler today (the f64 linear samplers used to step
/// back by a few ulps before their root was made monotone; [`step_back_rows`] keeps watch).
fn continuous_fault<F: Float, S: ContinuousSampler<F>>(s: &S, us: &[F]) -> Option<String> {
    continuous_fault_with(s, us, 0)
}

fn continuous_fault_with<F: Float, S: ContinuousSampler<F>>(
    s: &S,
    us: &[F],
    step_back: u64,
) -> Option<String> {
    let (lo, hi) = s.support();
    let mut previous = F::neg_infinity();
    for &u in us {
        let (x, p) = s.sample_with_pdf(u);
        if !(x.is_finite() && lo <= x && x <= hi) {
            return Some(format!("sample({u:e}) = {x:e} outside [{lo:e}, {hi:e}]"));
        }
        if !(p.is_finite() && p > F::ZERO) {
            return Some(format!("pdf at sample({u:e}) = {x:e} is {p:e}"));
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
        let tolerance = F::from_f64(step_back as f64) * F::epsilon() * lo.abs().max(x.abs());
        if x < previous && previous - x > tolerance {
            return Some(format!("not monotone at u = {u:e}: {x:e} < {previous:e}"));
        }
        previous = x;
    }
    None
}

/// The first broken invariant of a discrete sampler over `us`, if any.
fn discrete_fault<F: Float, D: DiscreteSampler<F>>(d: &D, us: &[F]) -> Option<String> {
    for &u in us {
        let pick = d.sample_discrete(u);
        if pick.index >= d.len() {
            return Some(format!("index {} ≥ {} at u = {u:e}", pick.index, d.len()));
        }
        let pmf = d.pmf(pick.index);
        if !(pmf > F::ZERO && pick.probability == pmf) {
            return Some(format!(
                "zero-probability bin {} (pmf {pmf:e}) at u = {u:e}",
                pick.index
            ));
        }
        if !(pick.remaining_u >= F::ZERO && pick.remaining_u < F::ONE) {
            return Some(format!("remaining_u = {:e} at u = {u:e}", pick.remaining_u));
        }
    }
    None
}

/// The worst step back, in ulps of x, of the f64 linear samplers over the 10⁵ f64 values below
/// 1 and around ½, at the inputs where the earlier root formula stepped back: must be 0.
fn step_back_rows(report: &mut Report) {
    let worst_step = |s: &dyn ContinuousSampler<f64>, centre: f64| -> (u64, f64) {
        let mut u = centre;
        for _ in 0..50_000 {
            u = u.next_up().min(f64::ONE_MINUS_EPSILON);
        }
        let mut above = s.sample(u);
        let mut worst = (0u64, u);
        for _ in 0..100_000 {
            u = u.next_down();
            let x = s.sample(u);
            if x > above && mc_core::ulp::ulp_distance(x, above) > worst.0 {
                worst = (mc_core::ulp::ulp_distance(x, above), u);
            }
            above = x;
        }
        worst
    };
    let linear = Linear::<f64>::new(1e-3, 1.0).expect("valid");
    let table =
        PiecewiseLinear1D::<f64>::new(&[0.53125, 0.0, 0.0, 0.0, 1216.0, 0.0, 8704.0], -119.0, 0.0)
            .expect("valid");
    for (name, sampler, centre) in [
        (
            "Linear(1e-3, 1) [f64], u near 1",
            &linear as &dyn ContinuousSampler<f64>,
            f64::ONE_MINUS_EPSILON,
        ),
        (
            "PiecewiseLinear1D([0.53125,0,0,0,1216,0,8704] on [−119, 0]) [f64], u near ½",
            &table,
            0.5,
        ),
    ] {
        let (ulps, at) = worst_step(sampler, centre);
        report.add(
            "extreme",
            name,
            "monotone: worst step back (ulps of x)",
            format!("{ulps}"),
            format!("u = {at:e}"),
            "0",
            100_000,
            u64::from(ulps > 0),
        );
    }
}

/// Tallies one family of parameters.
struct Family {
    subject: String,
    tried: u64,
    accepted: u64,
    faults: Vec<String>,
}

impl Family {
    fn new(subject: impl Into<String>) -> Self {
        Self {
            subject: subject.into(),
            tried: 0,
            accepted: 0,
            faults: Vec::new(),
        }
    }

    /// Builds with `build` and checks with `check`, catching panics. A rejection must be `Err`.
    fn try_one<T, E: Debug>(
        &mut self,
        label: &str,
        build: impl FnOnce() -> Result<T, E>,
        check: impl FnOnce(&T) -> Option<String>,
    ) {
        self.tried += 1;
        let outcome = catch_unwind(AssertUnwindSafe(|| match build() {
            Ok(s) => {
                let fault = check(&s);
                (true, fault)
            }
            Err(_) => (false, None),
        }));
        match outcome {
            Ok((accepted, fault)) => {
                self.accepted += u64::from(accepted);
                if let Some(f) = fault {
                    self.faults.push(format!("{label}: {f}"));
                }
            }
            Err(_) => self.faults.push(format!("{label}: panicked")),
        }
    }

    fn finish(self, report: &mut Report) {
        let worst = if self.faults.is_empty() {
            format!(
                "ok: {} accepted, {} refused with a typed error",
                self.accepted,
                self.tried - self.accepted
            )
        } else {
            format!("{} faults", self.faults.len())
        };
        let at = self.faults.first().cloned().unwrap_or_default();
        report.add(
            "extreme",
            self.subject,
            "invariants or a typed error, no panic",
            worst,
            at,
            "holds",
            self.tried,
            self.faults.len() as u64,
        );
    }
}

fn scalars<F: Float>() -> Vec<F> {
    let mut v: Vec<F> = vec![
        F::zero(),
        F::from_f64(f64::from(f32::from_bits(1))),
        F::from_f64(f64::from(f32::from_bits(0x007f_ffff))),
    ];
    v.push(F::from_f64(f64::from(f32::MIN_POSITIVE)));
    v.push(F::min_positive_value());
    v.extend(
        [1e-30, 1e-10, 1e-3, 0.5, 1.0, 3.7, 1e3, 1e10, 1e30, 1e38]
            .iter()
            .map(|&x| F::from_f64(x)),
    );
    v.push(F::from_f64(f64::from(f32::MAX)));
    v.push(F::max_value());
    v.push(F::infinity());
    v.push(F::nan());
    v.push(-F::ONE);
    v.dedup();
    v
}

fn analytic<F: Float>(report: &mut Report) {
    let us = uniforms::<F>();
    let mut family = Family::new(format!(
        "Exponential rates from subnormal to MAX [{}]",
        F::NAME
    ));
    for rate in scalars::<F>() {
        family.try_one(
            &format!("rate {rate:e}"),
            || Exponential::new(rate),
            |s| {
                continuous_fault(s, &us).or_else(|| {
                    (!s.max_sample().is_finite()).then(|| "max_sample not finite".into())
                })
            },
        );
    }
    family.finish(report);

    let mut family = Family::new(format!("TruncatedExponential rates × max [{}]", F::NAME));
    for rate in scalars::<F>() {
        for max in [
            F::from_f64(1e-30),
            F::ONE,
            F::from_f64(1e30),
            F::from_f64(f64::from(f32::MAX)),
        ] {
            family.try_one(
                &format!("rate {rate:e}, max {max:e}"),
                || TruncatedExponential::new(rate, max),
                |s| continuous_fault(s, &us),
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!(
        "Linear(a, b) over extreme end values [{}]",
        F::NAME
    ));
    for a in scalars::<F>() {
        for b in [
            F::ZERO,
            F::from_f64(f64::from(f32::from_bits(1))),
            F::ONE,
            F::from_f64(1e30),
            F::from_f64(f64::from(f32::MAX)),
        ] {
            family.try_one(
                &format!("a {a:e}, b {b:e}"),
                || Linear::new(a, b),
                |s| continuous_fault_with(s, &us, 0),
            );
        }
    }
    family.finish(report);

    let mut family = Family::new(format!("Tent radii from subnormal to MAX [{}]", F::NAME));
    for radius in scalars::<F>() {
        family.try_one(
            &format!("radius {radius:e}"),
            || Tent::new(radius),
            |s| continuous_fault(s, &us),
        );
    }
    family.finish(report);
}

/// A deterministic pseudo-random value in `[0, 1)` for index `i`.
fn hash01(i: u64) -> f64 {
    let mut z = i.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    (z >> 11) as f64 / (1u64 << 53) as f64
}

fn every_table<F: Float>(family: &mut Family, label: &str, values: &[F], us: &[F]) {
    let n = values.len();
    family.try_one(
        &format!("{label}: PiecewiseConstant1D"),
        || PiecewiseConstant1D::new(values, F::ZERO, F::ONE),
        |s| continuous_fault(s, us).or_else(|| discrete_fault(s, us)),
    );
    family.try_one(
        &format!("{label}: PiecewiseLinear1D"),
        || PiecewiseLinear1D::new(values, F::ZERO, F::ONE),
        |s| continuous_fault_with(s, us, 0),
    );
    family.try_one(
        &format!("{label}: AliasTable"),
        || AliasTable::new(values),
        |s| discrete_fault(s, us),
    );
    let width = (1..=n)
        .rev()
        .find(|w| n.is_multiple_of(*w) && w * w <= n)
        .map_or(1, |w| n / w);
    family.try_one(
        &format!("{label}: PiecewiseConstant2D {width}×{}", n / width),
        || PiecewiseConstant2D::new(values, width, n / width, [F::ZERO; 2], [F::ONE; 2]),
        |map| {
            for (k, &u0) in us.iter().enumerate() {
                let u = [u0, us[(k * 31 + 7) % us.len()]];
                let p = map.sample(u);
                let pdf = map.pdf(p);
                let (x, y) = (p.to_array()[0], p.to_array()[1]);
                if !(x >= F::ZERO
                    && x <= F::ONE
                    && y >= F::ZERO
                    && y <= F::ONE
                    && pdf > F::ZERO
                    && pdf.is_finite())
                {
                    return Some(format!("sample({u:?}) = ({x:e}, {y:e}) with pdf {pdf:e}"));
                }
            }
            None
        },
    );
}

fn tables<F: Float>(quick: bool, report: &mut Report) {
    let us = uniforms::<F>();
    let mut family = Family::new(format!("tables of one entry [{}]", F::NAME));
    for v in [
        F::ONE,
        F::from_f64(f64::from(f32::from_bits(1))),
        F::max_value(),
        F::ZERO,
        F::nan(),
    ] {
        every_table(&mut family, &format!("[{v:e}]"), &[v], &us);
    }
    family.finish(report);

    let big = if quick { 1usize << 20 } else { 1 << 24 };
    let values: Vec<F> = (0..big as u64)
        .map(|i| {
            if i % 8 == 3 {
                F::ZERO
            } else {
                F::from_f64(hash01(i) * 10.0)
            }
        })
        .collect();
    let mut family = Family::new(format!("tables of {big} entries [{}]", F::NAME));
    every_table(
        &mut family,
        &format!("{big} pseudo-random, 1/8 zero"),
        &values,
        &us,
    );
    drop(values);
    family.finish(report);

    let mut family = Family::new(format!("values spanning 1e-38 .. 1e38 [{}]", F::NAME));
    let span: Vec<F> = (0..=760)
        .map(|k| F::from_f64(10f64.powf(-38.0 + f64::from(k) / 10.0)))
        .collect();
    every_table(&mut family, "761 geometric", &span, &us);
    let mut alternating = span.clone();
    alternating.reverse();
    for (k, v) in alternating.iter_mut().enumerate() {
        if k % 2 == 1 {
            *v = F::from_f64(1e-38);
        }
    }
    every_table(&mut family, "alternating 1e38 and 1e-38", &alternating, &us);
    family.finish(report);

    let mut family = Family::new(format!("denormal weights [{}]", F::NAME));
    let tiny = F::min_positive_value() * F::from_f64(2f64.powi(-20));
    let smallest = F::from_f64(if F::MANTISSA_DIGITS == 24 {
        f64::from(f32::from_bits(1))
    } else {
        f64::from_bits(1)
    });
    every_table(
        &mut family,
        "1000 × smallest subnormal",
        &[smallest; 1000],
        &us,
    );
    every_table(
        &mut family,
        "subnormal ramp",
        &(1..=64).map(|k| tiny * F::from_u64(k)).collect::<Vec<_>>(),
        &us,
    );
    every_table(
        &mut family,
        "[1, subnormal, 0, subnormal]",
        &[F::ONE, smallest, F::ZERO, tiny],
        &us,
    );
    family.finish(report);

    // A single non-zero bin among 10⁶: every uniform must land in it.
    let n = 1_000_000usize;
    let hot = 654_321usize;
    let mut single = vec![F::ZERO; n];
    single[hot] = F::from_f64(0.3);
    let lattice: Vec<F> = {
        let step = if quick { 251u64 } else { 1 };
        let count = 1u64 << 24;
        let mut v: Vec<F> = (0..count)
            .step_by(step as usize)
            .map(|k| F::from_f64(k as f64 / count as f64))
            .collect();
        v.push(F::ONE_MINUS_EPSILON);
        v.extend(us.iter().copied());
        v
    };
    let mut family = Family::new(format!(
        "one non-zero bin among 10⁶, on the 2⁻²⁴ lattice [{}]",
        F::NAME
    ));
    let lands =
        |index: usize, u: F| (index != hot).then(|| format!("u = {u:e} picked bin {index}"));
    family.try_one(
        "PiecewiseConstant1D",
        || PiecewiseConstant1D::new(&single, F::ZERO, F::ONE),
        |s| {
            lattice
                .iter()
                .find_map(|&u| lands(s.sample_discrete(u).index, u))
                .or_else(|| {
                    lattice.iter().find_map(|&u| {
                        let x = s.sample(u);
                        (s.bin_of(x) != hot || !(s.pdf(x) > F::ZERO))
                            .then(|| format!("sample({u:e}) = {x:e} outside the bin"))
                    })
                })
        },
    );
    family.try_one(
        "AliasTable",
        || AliasTable::new(&single),
        |s| {
            lattice
                .iter()
                .find_map(|&u| lands(s.sample_discrete(u).index, u))
        },
    );
    family.try_one(
        "PiecewiseConstant2D 1000×1000",
        || PiecewiseConstant2D::new(&single, 1000, 1000, [F::ZERO; 2], [F::ONE; 2]),
        |map| {
            let (column, row) = (hot % 1000, hot / 1000);
            let grid = if quick { 256 } else { 2048 };
            let mut axis: Vec<F> = (0..grid)
                .map(|k| F::from_f64(f64::from(k) / f64::from(grid)))
                .collect();
            axis.push(F::ONE_MINUS_EPSILON);
            for &a in &axis {
                for &b in &axis {
                    let p = map.sample([a, b]).to_array();
                    let (c, r) = (
                        (p[0].into_f64() * 1000.0) as usize,
                        (p[1].into_f64() * 1000.0) as usize,
                    );
                    if c != column || r != row || !(map.pdf(map.sample([a, b])) > F::ZERO) {
                        return Some(format!("u = ({a:e}, {b:e}) sampled cell ({c}, {r})"));
                    }
                }
            }
            None
        },
    );
    family.finish(report);
}

fn directions<F: Float>(report: &mut Report) {
    let mut axis: Vec<F> = (0..64).map(|k| F::from_f64(f64::from(k) / 64.0)).collect();
    let (mut lo, mut hi) = (F::ZERO, F::ONE_MINUS_EPSILON);
    for _ in 0..64 {
        axis.push(lo);
        axis.push(hi);
        lo = lo.next_up();
        hi = hi.next_down();
    }
    let eps = F::epsilon().into_f64();
    // `inside`: in the cap, or on the upper hemisphere for the lobe.
    let direction_fault = |w: F::Vec3, pdf: F, back: [F; 2], inside: bool| -> Option<String> {
        let length = w.length_squared().into_f64();
        if !((length - 1.0).abs() <= 8.0 * eps && inside && pdf > F::ZERO && pdf.is_finite()) {
            return Some(format!("w = {w:?}, pdf {pdf:e}"));
        }
        if !(back.iter().all(|&b| b >= F::ZERO && b < F::ONE)) {
            return Some(format!("invert = {back:?}"));
        }
        None
    };

    let mut family = Family::new(format!("UniformCone apertures 1e-7 rad .. π [{}]", F::NAME));
    let mut worst_relative = 0.0f64;
    let mut thetas: Vec<f64> = (0..=40)
        .map(|k| 1e-7 * (std::f64::consts::PI / 1e-7).powf(f64::from(k) / 40.0))
        .collect();
    thetas.push(0.0);
    for theta in thetas {
        let t = F::from_f64(theta);
        family.try_one(
            &format!("θmax {theta:e}"),
            || UniformCone::from_half_angle(t),
            |cone| {
                let exact = 2.0 * (0.5 * t.into_f64()).sin().powi(2);
                worst_relative = worst_relative
                    .max((cone.one_minus_cos_theta_max().into_f64() - exact).abs() / exact / eps);
                for &a in &axis {
                    for &b in &axis {
                        let w = cone.sample([a, b]);
                        if let Some(f) =
                            direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
                        {
                            return Some(format!("u = ({a:e}, {b:e}): {f}"));
                        }
                    }
                }
                None
            },
        );
    }
    for cos in [F::ONE, F::ONE_MINUS_EPSILON, F::HALF, F::ZERO, -F::ONE] {
        family.try_one(
            &format!("cos θmax {cos:e}"),
            || UniformCone::new(cos),
            |cone| {
                let w = cone.sample([F::ONE_MINUS_EPSILON, F::HALF]);
                direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
            },
        );
    }
    for s2 in [
        F::ZERO,
        F::from_f64(1e-30),
        F::from_f64(1e-14),
        F::HALF,
        F::ONE,
    ] {
        family.try_one(
            &format!("sin²θmax {s2:e}"),
            || UniformCone::from_sin_squared_theta_max(s2),
            |cone| {
                let w = cone.sample([F::ONE_MINUS_EPSILON, F::HALF]);
                direction_fault(w, cone.pdf(w), cone.invert(w), cone.contains(w))
            },
        );
    }
    family.finish(report);
    report.add(
        "extreme",
        format!("UniformCone apertures 1e-7 rad .. π [{}]", F::NAME),
        "1 − cos θmax, relative to 2 sin²(θ/2) in f64 (ε)",
        format!("{worst_relative:.2}"),
        "",
        "4 ε",
        41,
        u64::from(!(worst_relative <= 4.0)),
    );

    let mut family = Family::new(format!("CosinePowerLobe exponents 0 .. 1e6 [{}]", F::NAME));
    let mut worst_mismatch = 0.0f64;
    for n in [
        0.0,
        1e-6,
        0.5,
        1.0,
        10.0,
        100.0,
        1e3,
        1e4,
        1e5,
        1e6,
        1e30,
        f64::from(f32::MAX),
        f64::INFINITY,
        -1.0,
    ] {
        let exponent = F::from_f64(n);
        family.try_one(
            &format!("n {n:e}"),
            || CosinePowerLobe::new(exponent),
            |lobe| {
                for &a in &axis {
                    for &b in &axis {
                        let (w, p) = lobe.sample_with_pdf([a, b]);
                        let pdf = lobe.pdf(w);
                        if !(w.z() > F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): z = {:e}", w.z()));
                        }
                        if let Some(f) = direction_fault(w, p, lobe.invert(w), w.z() >= F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): {f}"));
                        }
                        if !(pdf.is_finite() && pdf >= F::ZERO) {
                            return Some(format!("u = ({a:e}, {b:e}): pdf(w) = {pdf:e}"));
                        }
                        if pdf > F::ZERO {
                            worst_mismatch = worst_mismatch
                                .max((pdf.into_f64() - p.into_f64()).abs() / p.into_f64());
                        }
                    }
                }
                None
            },
        );
    }
    family.finish(report);
    report.add(
        "extreme",
        format!("CosinePowerLobe exponents 0 .. 1e6 [{}]", F::NAME),
        "pdf(sample) vs sample_with_pdf, relative (measured)",
        format!("{worst_mismatch:.3e}"),
        "",
        "—",
        1,
        0,
    );
}

/// Runs every family in f32 and f64 and appends the rows.
pub fn run(quick: bool, report: &mut Report) {
    step_back_rows(report);
    analytic::<f32>(report);
    analytic::<f64>(report);
    tables::<f32>(quick, report);
    tables::<f64>(quick, report);
    directions::<f32>(report);
    directions::<f64>(report);
}
