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

mod analytic;
mod directions;
mod distributions;
mod lights;
mod lobes;
mod tables;

use analytic::analytic;
use directions::directions;
use distributions::distributions;
use lights::lights;
use lobes::lobes;
use tables::tables;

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

/// Runs every family in f32 and f64 and appends the rows.
pub fn run(quick: bool, report: &mut Report) {
    step_back_rows(report);
    analytic::<f32>(report);
    analytic::<f64>(report);
    tables::<f32>(quick, report);
    tables::<f64>(quick, report);
    directions::<f32>(report);
    directions::<f64>(report);
    lights::<f32>(report);
    lights::<f64>(report);
    lobes::<f32>(report);
    lobes::<f64>(report);
    distributions::<f32>(report);
    distributions::<f64>(report);
}
