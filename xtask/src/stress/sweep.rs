//! Exhaustive sweeps of the continuous 1D samplers over every f32 in `[0, 1)`. The subjects
//! are the catalogue's: each continuous 1D entry lists its swept parameter sets and their f64
//! references ([`catalogue::Continuous1D`], [`catalogue::references`]).
//!
//! The f32 values in `[0, 1)` are exactly the bit patterns `0 ..= 0x3f7f_ffff` (0 up to
//! `1 − 2⁻²⁴`), in increasing order: 1,065,353,216 of them. A full sweep visits each one; the
//! quick sweep visits the first and the last 2¹⁶ and every `QUICK_STRIDE`-th pattern between.
//!
//! At every `u` it checks, for `(x, p) = sample_with_pdf(u)`:
//! - `x` finite and inside `support()`;
//! - `x ≥` the previous sample (monotone non-decreasing in `u`);
//! - `p` finite and positive (every sampler here has positive density at every sample), and
//!   equal to `pdf(sample(u))` with `sample(u) == x`;
//! - `invert(x) ∈ [0, 1)` and `|invert(x) − u| ≤ bound·(ε + pdf(x)·ulp(x))`, the round-trip
//!   bound the crate states (ε = 2⁻²³);
//! - the distance in ulps of `x` from an f64 reference computed independently of the crate
//!   (different algebraic forms where the crate's would lose digits, a Newton polish where
//!   the inverse is a root). For the normal family and the logistics the reference is the
//!   crate's own f64 sampler ([`catalogue::references::own_f64`]), whose accuracy `tests/normal_family.rs`
//!   and the logistic tests measure against 60-digit values: the row then checks that the f32
//!   sampler is the f64 one rounded, not the f64 one itself.

use std::sync::Arc;
use std::thread;

use mc_core::ulp::{ulp_distance, ulps_from_reference};
use mc_inversion::ContinuousSampler;

use crate::catalogue;
use crate::registry::build;

use super::report::{Report, Worst, f32_input};

/// The bit pattern one past the last f32 below 1: the number of f32 values in `[0, 1)`.
pub const END: u32 = 0x3f80_0000;
/// The stride of the quick sweep between its exhaustive ends.
pub const QUICK_STRIDE: u32 = 509;
const EDGE: u32 = 1 << 16;

/// Bit-pattern ranges `(start, end, step)`, visited in order: the inputs of an exhaustive or
/// strided f32 sweep. Shared by the 1D sweeps and the kernel sweeps.
#[derive(Clone, Debug)]
pub struct PatternRanges(pub Vec<(u32, u32, u32)>);

impl PatternRanges {
    fn range_len(&(start, end, step): &(u32, u32, u32)) -> u64 {
        u64::from(end - start).div_ceil(u64::from(step))
    }

    /// The number of patterns visited.
    pub fn len(&self) -> u64 {
        self.0.iter().map(Self::range_len).sum()
    }

    /// Calls `f(index, pattern)` for the visiting indices `from..to`, in order.
    pub fn visit(&self, from: u64, to: u64, mut f: impl FnMut(u64, u32)) {
        let mut offset = 0u64;
        for r in &self.0 {
            let len = Self::range_len(r);
            let lo = from.max(offset);
            let hi = to.min(offset + len);
            if lo < hi {
                let (start, _, step) = *r;
                let mut bits = start + ((lo - offset) as u32) * step;
                for index in lo..hi {
                    f(index, bits);
                    bits = bits.wrapping_add(step);
                }
            }
            offset += len;
        }
    }
}

/// Which bit patterns a sweep visits, in increasing order.
#[derive(Clone, Debug)]
pub struct Plan {
    ranges: PatternRanges,
    /// `sample_with_pdf` is compared with `(sample, pdf(sample))` at every input whose bit
    /// pattern is a multiple of this (it doubles the cost of an input).
    consistency_every: u32,
}

impl Plan {
    /// Every f32 in `[0, 1)`.
    pub fn full() -> Self {
        Self {
            ranges: PatternRanges(vec![(0, END, 1)]),
            consistency_every: 16,
        }
    }

    /// The first and last 2¹⁶ values, and every `QUICK_STRIDE`-th between.
    pub fn quick() -> Self {
        Self {
            ranges: PatternRanges(vec![
                (0, EDGE, 1),
                (EDGE, END - EDGE, QUICK_STRIDE),
                (END - EDGE, END, 1),
            ]),
            consistency_every: 1,
        }
    }

    /// The number of values visited.
    pub fn len(&self) -> u64 {
        self.ranges.len()
    }

    /// Calls `f` on the patterns with visiting index in `from..to`, in order.
    fn visit(&self, from: u64, to: u64, mut f: impl FnMut(u32)) {
        self.ranges.visit(from, to, |_, bits| f(bits));
    }
}

/// What one thread saw over its share of the inputs.
#[derive(Clone, Copy, Default)]
pub struct Stats {
    support: Worst<f32>,
    monotone: Worst<f32>,
    pdf: Worst<f32>,
    consistency: Worst<f32>,
    invert_range: Worst<f32>,
    round_trip: Worst<f32>,
    ulps: Worst<f32>,
    /// Samples at 0, 1, 2 and more than 2 ulps from the reference.
    histogram: [u64; 4],
    first: Option<(f32, f32)>,
    last: Option<(f32, f32)>,
}

impl Stats {
    fn merge_after(&mut self, later: &Stats) {
        if let (Some((_, x_prev)), Some((u, x))) = (self.last, later.first) {
            self.monotone.record(step_back(x_prev, x), 0.0, u);
        }
        self.support.merge(&later.support);
        self.monotone.merge(&later.monotone);
        self.pdf.merge(&later.pdf);
        self.consistency.merge(&later.consistency);
        self.invert_range.merge(&later.invert_range);
        self.round_trip.merge(&later.round_trip);
        self.ulps.merge(&later.ulps);
        for (a, b) in self.histogram.iter_mut().zip(later.histogram) {
            *a += b;
        }
        if self.first.is_none() {
            self.first = later.first;
        }
        if later.last.is_some() {
            self.last = later.last;
        }
    }
}

/// How far `x` steps back below `previous`, in ulps (0 when it does not).
#[inline]
fn step_back(previous: f32, x: f32) -> f64 {
    if x >= previous {
        0.0
    } else {
        ulp_distance(x, previous) as f64
    }
}

/// The spacing of f32 at `x`.
#[inline]
fn spacing(x: f32) -> f64 {
    let a = x.abs();
    a.next_up() as f64 - a as f64
}

/// [`sweep_range`] for one f32 sampler, compiled for its type (built by [`sweeper`] where the
/// type is known, in `registry::continuous`), so that the sweep's inner loop calls the sampler
/// directly, not through a trait object.
pub type Sweeper = Arc<dyn Fn(&Subject, &Plan, u64, u64) -> Stats + Send + Sync>;

/// The [`Sweeper`] of `sampler`.
pub fn sweeper<S: ContinuousSampler<f32> + Send + Sync + 'static>(sampler: S) -> Sweeper {
    Arc::new(move |subject, plan, from, to| sweep_range(&sampler, subject, plan, from, to))
}

/// One sampler under sweep: the f32 sampler, its f64 reference inverse and its bounds.
pub struct Subject {
    /// The sampler with its parameters, as printed.
    pub name: String,
    /// The sweep of the f32 sampler.
    pub sweeper: Sweeper,
    /// The exact inverse CDF evaluated in f64.
    pub reference: Box<dyn Fn(f64) -> f64 + Sync>,
    /// The stated round-trip bound, in units of `ε + pdf(x)·ulp(x)`.
    pub round_trip_bound: f64,
    /// The ulp error allowed against the reference.
    pub ulp_limit: u64,
}

fn sweep_range<S: ContinuousSampler<f32>>(
    s: &S,
    subject: &Subject,
    plan: &Plan,
    from: u64,
    to: u64,
) -> Stats {
    let (lo, hi) = s.support();
    let eps = f64::from(f32::EPSILON);
    let mut st = Stats::default();
    let mut previous: Option<f32> = None;
    plan.visit(from, to, |bits| {
        let u = f32::from_bits(bits);
        let (x, p) = s.sample_with_pdf(u);
        st.support.flag(!(x.is_finite() && lo <= x && x <= hi), u);
        if let Some(px) = previous {
            st.monotone.record(step_back(px, x), 0.0, u);
        } else {
            st.first = Some((u, x));
        }
        previous = Some(x);
        st.pdf.flag(!(p.is_finite() && p > 0.0), u);
        if bits % plan.consistency_every == 0 {
            let x_again = s.sample(u);
            let p_again = s.pdf(x_again);
            st.consistency.flag(!(x_again == x && p_again == p), u);
        }
        let back = s.invert(x);
        st.invert_range.flag(!((0.0..1.0).contains(&back)), u);
        let error = (f64::from(back) - f64::from(u)).abs() / (eps + f64::from(p) * spacing(x));
        st.round_trip.record(error, subject.round_trip_bound, u);
        let ulps = ulps_from_reference(x, (subject.reference)(f64::from(u)));
        st.histogram[(ulps.min(3)) as usize] += 1;
        st.ulps.record(ulps as f64, subject.ulp_limit as f64, u);
    });
    st.last = previous.map(|x| (f32::NAN, x));
    st
}

/// Sweeps one subject on `threads` threads and appends its rows.
pub fn sweep(subject: &Subject, plan: &Plan, threads: usize, report: &mut Report) {
    let n = plan.len();
    let started = std::time::Instant::now();
    let threads = threads.max(1) as u64;
    let parts: Vec<Stats> = thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (from, to) = (n * t / threads, n * (t + 1) / threads);
                scope.spawn(move || (subject.sweeper)(subject, plan, from, to))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("sweep thread panicked"))
            .collect()
    });
    let mut total = Stats::default();
    for part in &parts {
        total.merge_after(part);
    }
    eprintln!(
        "stress: swept {} over {n} inputs in {:.1} s",
        subject.name,
        started.elapsed().as_secs_f64()
    );
    let name = &subject.name;
    let at = |w: &Worst<f32>| w.at.map(f32_input).unwrap_or_default();
    let group = "1D sweep";
    let flag_row = |report: &mut Report, check: &'static str, w: &Worst<f32>| {
        let worst = if w.violations == 0 {
            "ok".to_string()
        } else {
            "FAILED".to_string()
        };
        let at = if w.violations == 0 {
            String::new()
        } else {
            at(w)
        };
        report.add(
            group,
            name.clone(),
            check,
            worst,
            at,
            "holds",
            w.count,
            w.violations,
        );
    };
    flag_row(report, "finite, inside support", &total.support);
    report.add(
        group,
        name.clone(),
        "monotone (worst step back, ulps)",
        format!("{}", total.monotone.value),
        if total.monotone.violations > 0 {
            at(&total.monotone)
        } else {
            String::new()
        },
        "0",
        total.monotone.count,
        total.monotone.violations,
    );
    flag_row(report, "pdf finite and > 0", &total.pdf);
    flag_row(
        report,
        "sample_with_pdf = (sample, pdf(sample))",
        &total.consistency,
    );
    flag_row(report, "invert in [0, 1)", &total.invert_range);
    report.add(
        group,
        name.clone(),
        "round trip (ε + p·ulp units)",
        format!("{:.3}", total.round_trip.value),
        at(&total.round_trip),
        format!("{}", subject.round_trip_bound),
        total.round_trip.count,
        total.round_trip.violations,
    );
    let h = total.histogram;
    report.add(
        group,
        name.clone(),
        "ulps vs f64 reference",
        format!(
            "{} (0: {}, 1: {}, 2: {}, >2: {})",
            total.ulps.value, h[0], h[1], h[2], h[3]
        ),
        if total.ulps.value > 0.0 {
            at(&total.ulps)
        } else {
            String::new()
        },
        format!("{}", subject.ulp_limit),
        total.ulps.count,
        total.ulps.violations,
    );
}

/// Sweeps every subject of the catalogue's continuous 1D entries ([`catalogue::Swept`]), in
/// catalogue order, appending rows to `report`. The secondary parameter sets (a rate whose
/// division rounds, a decreasing ramp, ...) always get the quick plan, to keep the full sweep
/// within a few minutes.
pub fn run(plan: &Plan, threads: usize, report: &mut Report) {
    let secondary = Plan::quick();
    for (entry, continuous) in catalogue::continuous_1d() {
        for swept in (continuous.swept)() {
            let subject = subject(entry.name, continuous, &swept)
                .unwrap_or_else(|e| panic!("the catalogue's sweep subject is valid: {e}"));
            let plan = if swept.always_quick { &secondary } else { plan };
            sweep(&subject, plan, threads, report);
        }
    }
}

/// The f32 sampler and the f64 reference of one sweep subject of entry `name`.
fn subject(
    name: &str,
    continuous: &catalogue::Continuous1D,
    swept: &catalogue::Swept,
) -> Result<Subject, String> {
    let sweeper = build::<f32>(name, &swept.params)?
        .sweeper
        .ok_or_else(|| format!("`{name}` is not a continuous 1D sampler"))?;
    Ok(Subject {
        name: swept.label.clone(),
        sweeper,
        reference: (swept.reference)(&swept.params)?,
        round_trip_bound: continuous.round_trip_bound,
        ulp_limit: continuous.ulp_limit,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use mc_core::Float;

    #[test]
    fn plans_count_every_f32_below_one() {
        assert_eq!(Plan::full().len(), 1_065_353_216);
        assert_eq!(f32::from_bits(END - 1), f32::ONE_MINUS_EPSILON);
        let quick = Plan::quick();
        let mut seen = Vec::new();
        quick.visit(0, quick.len(), |b| seen.push(b));
        assert_eq!(seen.len() as u64, quick.len());
        assert!(seen.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(*seen.last().unwrap(), END - 1);
        let mut halves = Vec::new();
        quick.visit(0, 1000, |b| halves.push(b));
        quick.visit(1000, quick.len(), |b| halves.push(b));
        assert_eq!(halves, seen);
    }

    #[test]
    fn every_subject_builds_with_its_reference() {
        let mut count = 0;
        for (entry, continuous) in catalogue::continuous_1d() {
            for swept in (continuous.swept)() {
                let s = subject(entry.name, continuous, &swept).expect("a valid subject");
                let sampler = build::<f32>(entry.name, &swept.params)
                    .ok()
                    .and_then(|b| b.continuous)
                    .expect("a 1D sampler");
                let x = sampler.sample(0.5);
                let reference = (s.reference)(0.5);
                assert!(
                    ulps_from_reference(x, reference) <= s.ulp_limit,
                    "{}: {x} vs {reference}",
                    s.name
                );
                count += 1;
            }
        }
        assert_eq!(count, 17, "the sweep's subjects");
    }
}
