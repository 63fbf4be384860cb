//! Exhaustive sweeps of the continuous 1D samplers over every f32 in `[0, 1)`.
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
//!   crate's own f64 sampler ([`own_f64_reference`]), whose accuracy `tests/normal_family.rs`
//!   and the logistic tests measure against 60-digit values: the row then checks that the f32
//!   sampler is the f64 one rounded, not the f64 one itself.
//!
//! (About 600 lines: the range walker, the sweep statistics and the f64 reference of each
//! swept sampler.)

use std::thread;

use mc_core::Sampler;
use mc_core::ulp::{ulp_distance, ulps_from_reference};
use mc_inversion::{
    ContinuousSampler, Exponential, Linear, LogNormal, Logistic, Normal, PiecewiseConstant1D,
    PiecewiseLinear1D, Tent, TrimmedLogistic, TruncatedExponential,
};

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
struct Stats {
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

/// One sampler under sweep: the f32 sampler, its f64 reference inverse and its bounds.
pub struct Subject<S> {
    /// The sampler with its parameters, as printed.
    pub name: String,
    /// The f32 sampler.
    pub sampler: S,
    /// The exact inverse CDF evaluated in f64.
    pub reference: Box<dyn Fn(f64) -> f64 + Sync>,
    /// The stated round-trip bound, in units of `ε + pdf(x)·ulp(x)`.
    pub round_trip_bound: f64,
    /// The ulp error allowed against the reference.
    pub ulp_limit: u64,
}

fn sweep_range<S: ContinuousSampler<f32>>(
    subject: &Subject<S>,
    plan: &Plan,
    from: u64,
    to: u64,
) -> Stats {
    let s = &subject.sampler;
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
pub fn sweep<S: ContinuousSampler<f32> + Sync>(
    subject: &Subject<S>,
    plan: &Plan,
    threads: usize,
    report: &mut Report,
) {
    let n = plan.len();
    let started = std::time::Instant::now();
    let threads = threads.max(1) as u64;
    let parts: Vec<Stats> = thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let (from, to) = (n * t / threads, n * (t + 1) / threads);
                scope.spawn(move || sweep_range(subject, plan, from, to))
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

// --- references ------------------------------------------------------------------------------

/// `x = −ln(1 − u)/λ` with `ln_1p`, exact enough in f64 for every f32 `u`.
fn exponential_reference(rate: f64) -> Box<dyn Fn(f64) -> f64 + Sync> {
    Box::new(move |u| -(-u).ln_1p() / rate)
}

/// `x = −ln(1 − u(1 − e^(−k)))/λ`: through `ln_1p(u·expm1(−k))` below u = ½, and through
/// `ln((1 − u) + u·e^(−k))` above, where `1 − u` is exact and the argument is far from 1.
fn truncated_exponential_reference(rate: f64, max: f64) -> Box<dyn Fn(f64) -> f64 + Sync> {
    let k = rate * max;
    Box::new(move |u| {
        if u < 0.5 {
            -(u * (-k).exp_m1()).ln_1p() / rate
        } else {
            -((1.0 - u) + u * (-k).exp()).ln() / rate
        }
    })
}

/// The root of `t(a(2 − t) + bt)/(a + b) = u`, polished by one Newton step.
fn linear_root(u: f64, a: f64, b: f64) -> f64 {
    if a == b {
        return u;
    }
    let denominator = a + ((1.0 - u) * a * a + u * b * b).sqrt();
    if denominator == 0.0 {
        return 0.0; // a = 0 and u = 0
    }
    let t0 = u * (a + b) / denominator;
    let cdf = t0 * (a * (2.0 - t0) + b * t0) / (a + b);
    let pdf = 2.0 * ((1.0 - t0) * a + t0 * b) / (a + b);
    if pdf > 0.0 {
        (t0 - (cdf - u) / pdf).clamp(0.0, 1.0)
    } else {
        t0
    }
}

/// The tent's inverse: `r(√(2u) − 1)` below u = ⅛ (no cancellation: √(2u) ≤ ½),
/// `−r(1 − 2u)/(1 + √(2u))` up to ½, and the mirror images above.
fn tent_reference(radius: f64) -> Box<dyn Fn(f64) -> f64 + Sync> {
    Box::new(move |u| {
        if u < 0.5 {
            let v = 2.0 * u;
            if v <= 0.25 {
                radius * (v.sqrt() - 1.0)
            } else {
                -radius * (1.0 - v) / (1.0 + v.sqrt())
            }
        } else {
            let w = 2.0 - 2.0 * u; // 1 − v, exact
            if w <= 0.25 {
                radius * (1.0 - w.sqrt())
            } else {
                radius * (1.0 - w) / (1.0 + w.sqrt())
            }
        }
    })
}

/// `min + h·(i + t)`. For `min > 0` the sum does not cancel; for the table on `[−119, 0]` it
/// does, by the same amount as in the crate, and its f64 error (~10⁻¹⁴) stays far below an
/// f32 ulp of the samples there (down to ~10⁻¹³ at the right end).
fn grid_point(min: f64, h: f64, i: usize, t: f64) -> f64 {
    min + h * (i as f64 + t)
}

/// A table's f64 CDF, accumulated like the crate documents (running sum over the total, in
/// order), recomputed here independently.
fn table_cdf(weights: &[f64]) -> Vec<f64> {
    let total: f64 = weights.iter().sum();
    let mut cdf = Vec::with_capacity(weights.len() + 1);
    let mut running = 0.0;
    cdf.push(0.0);
    for &w in weights {
        running += w;
        cdf.push((running / total).min(1.0));
    }
    let n = weights.len();
    cdf[n] = 1.0;
    cdf
}

/// The bin `i` with `C[i] ≤ u < C[i+1]` and the fraction of `u` inside it.
fn find_bin(cdf: &[f64], u: f64) -> (usize, f64) {
    let n = cdf.len() - 1;
    let i = cdf[1..n].partition_point(|&c| c <= u);
    let width = cdf[i + 1] - cdf[i];
    (
        i,
        if width > 0.0 {
            ((u - cdf[i]) / width).clamp(0.0, 1.0)
        } else {
            0.0
        },
    )
}

fn piecewise_constant_reference(
    values: &[f64],
    min: f64,
    max: f64,
) -> Box<dyn Fn(f64) -> f64 + Sync> {
    let cdf = table_cdf(values);
    let h = (max - min) / values.len() as f64;
    Box::new(move |u| {
        let (i, t) = find_bin(&cdf, u);
        grid_point(min, h, i, t)
    })
}

fn piecewise_linear_reference(
    values: &[f64],
    min: f64,
    max: f64,
) -> Box<dyn Fn(f64) -> f64 + Sync> {
    let masses: Vec<f64> = values.windows(2).map(|w| 0.5 * w[0] + 0.5 * w[1]).collect();
    let cdf = table_cdf(&masses);
    let h = (max - min) / masses.len() as f64;
    let nodes = values.to_vec();
    Box::new(move |u| {
        let (i, r) = find_bin(&cdf, u);
        let (a, b) = (nodes[i], nodes[i + 1]);
        let scale = a.max(b);
        let t = linear_root(r, a / scale, b / scale);
        grid_point(min, h, i, t)
    })
}

/// The representative subjects and sweeps them all, appending rows to `report`. The two
/// secondary parameter sets (a rate whose division rounds, a decreasing ramp) always get the
/// quick plan, to keep the full sweep within a few minutes.
pub fn run(plan: &Plan, threads: usize, report: &mut Report) {
    let secondary = Plan::quick();
    let exponential = |rate: f32, limit: u64| Subject {
        name: format!("Exponential({rate})"),
        sampler: Exponential::<f32>::new(rate).expect("representative rate"),
        reference: exponential_reference(f64::from(rate)),
        round_trip_bound: 2.0,
        ulp_limit: limit,
    };
    sweep(&exponential(1.0, 1), plan, threads, report);
    // The f32 sampler evaluates −ln_1p(−u)·(1/λ) in f64 and rounds once, so a rate whose
    // division rounds is held to the same 1 ulp.
    let mut second = exponential(3.7, 1);
    second.name.push_str(" (sampled)");
    sweep(&second, &secondary, threads, report);

    let (rate, max) = (1.5f32, 2.0f32);
    let truncated = Subject {
        name: format!("TruncatedExponential({rate}, {max})"),
        sampler: TruncatedExponential::<f32>::new(rate, max).expect("representative"),
        reference: truncated_exponential_reference(f64::from(rate), f64::from(max)),
        round_trip_bound: 2.0,
        ulp_limit: 1,
    };
    sweep(&truncated, plan, threads, report);

    for (a, b, sampled) in [(0.3f32, 5.0f32, false), (5.0, 0.3, true)] {
        let (a64, b64) = (f64::from(a), f64::from(b));
        let scale = a64.max(b64);
        let linear = Subject {
            name: format!(
                "Linear({a}, {b}){}",
                if sampled { " (sampled)" } else { "" }
            ),
            sampler: Linear::<f32>::new(a, b).expect("representative"),
            reference: Box::new(move |u| linear_root(u, a64 / scale, b64 / scale)),
            round_trip_bound: 2.0,
            ulp_limit: 1,
        };
        sweep(
            &linear,
            if sampled { &secondary } else { plan },
            threads,
            report,
        );
    }

    let radius = 1.5f32;
    let tent = Subject {
        name: format!("Tent({radius})"),
        sampler: Tent::<f32>::new(radius).expect("representative"),
        reference: tent_reference(f64::from(radius)),
        round_trip_bound: 2.0,
        ulp_limit: 1,
    };
    sweep(&tent, plan, threads, report);

    // 64 bins with zeros, a tiny bin and a dominant one, on [1, 9].
    let values: Vec<f32> = (0..64)
        .map(|i| match i % 8 {
            0 | 5 => 0.0,
            3 => 1e-6,
            _ => 1.0 + (i as f32 * 0.37).sin().abs() * 10.0,
        })
        .collect();
    let values64: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
    let constant = Subject {
        name: "PiecewiseConstant1D(64 bins, zeros, on [1, 9])".to_string(),
        sampler: PiecewiseConstant1D::<f32>::new(&values, 1.0, 9.0).expect("representative"),
        reference: piecewise_constant_reference(&values64, 1.0, 9.0),
        round_trip_bound: 4.0,
        ulp_limit: 1,
    };
    sweep(&constant, plan, threads, report);

    let nodes: Vec<f32> = vec![0.0, 0.0, 1.0, 3.0, 0.5, 0.0, 2.0, 2.0, 1e-5, 4.0, 0.0];
    let nodes64: Vec<f64> = nodes.iter().map(|&v| f64::from(v)).collect();
    let linear_table = Subject {
        name: "PiecewiseLinear1D([0,0,1,3,0.5,0,2,2,1e-5,4,0] on [1, 9])".to_string(),
        sampler: PiecewiseLinear1D::<f32>::new(&nodes, 1.0, 9.0).expect("representative"),
        reference: piecewise_linear_reference(&nodes64, 1.0, 9.0),
        round_trip_bound: 4.0,
        ulp_limit: 1,
    };
    sweep(&linear_table, plan, threads, report);

    // The table on which fuzz/piecewise_linear_1d found f64 stepping back by 16 ulps (the
    // cancellation in min + (i + t)·h with min = −119, max = 0): f32 must stay monotone.
    let nodes: Vec<f32> = vec![0.53125, 0.0, 0.0, 0.0, 1216.0, 0.0, 8704.0];
    let nodes64: Vec<f64> = nodes.iter().map(|&v| f64::from(v)).collect();
    let fuzzed = Subject {
        name: "PiecewiseLinear1D([0.53125,0,0,0,1216,0,8704] on [−119, 0])".to_string(),
        sampler: PiecewiseLinear1D::<f32>::new(&nodes, -119.0, 0.0).expect("accepted by the crate"),
        reference: piecewise_linear_reference(&nodes64, -119.0, 0.0),
        round_trip_bound: 4.0,
        ulp_limit: 1,
    };
    sweep(&fuzzed, plan, threads, report);

    normal_and_logistic(plan, threads, report);
}

/// The crate's own f64 sampler as the reference of its f32 counterpart, at the same `u`
/// (every f32 is an f64), except that `u = 0` is given as 2⁻¹⁴⁹ when `zero_as_smallest_f32`:
/// the samplers that read 0 as the smallest positive value of their own type (Normal,
/// LogNormal, Logistic) read it as 2⁻¹⁴⁹ in f32 and 2⁻¹⁰⁷⁴ in f64.
fn own_f64_reference<S>(sampler: S, zero_as_smallest_f32: bool) -> Box<dyn Fn(f64) -> f64 + Sync>
where
    S: Sampler<f64, Uniform = f64, Point = f64> + Sync + 'static,
{
    let smallest = f64::from(f32::from_bits(1));
    Box::new(move |u| {
        let u = if zero_as_smallest_f32 && u == 0.0 {
            smallest
        } else {
            u
        };
        sampler.sample(u)
    })
}

/// The normal family and the logistics, each against its own f64 sampler. The full plan
/// sweeps Normal, Logistic and TrimmedLogistic at pbrt's hair parameters over every f32; the
/// log-normal and the wide trimmed lobe always get the quick plan.
fn normal_and_logistic(plan: &Plan, threads: usize, report: &mut Report) {
    let secondary = Plan::quick();
    let (mean, sigma) = (1.0f32, 2.0f32);
    let normal = Subject {
        name: format!("Normal({mean}, {sigma}) vs its f64 sampler"),
        sampler: Normal::<f32>::new(mean, sigma).expect("representative"),
        reference: own_f64_reference(
            Normal::<f64>::new(f64::from(mean), f64::from(sigma)).expect("representative"),
            true,
        ),
        round_trip_bound: 2.0,
        ulp_limit: 1,
    };
    sweep(&normal, plan, threads, report);

    let (mu, sigma) = (0.0f32, 0.5f32);
    let log_normal = Subject {
        name: format!("LogNormal({mu}, {sigma}) vs its f64 sampler (sampled)"),
        sampler: LogNormal::<f32>::new(mu, sigma).expect("representative"),
        reference: own_f64_reference(
            LogNormal::<f64>::new(f64::from(mu), f64::from(sigma)).expect("representative"),
            true,
        ),
        round_trip_bound: 2.0,
        ulp_limit: 1,
    };
    sweep(&log_normal, &secondary, threads, report);

    let (mean, scale) = (0.5f32, 0.3f32);
    let logistic = Subject {
        name: format!("Logistic({mean}, {scale}) vs its f64 sampler"),
        sampler: Logistic::<f32>::new(mean, scale).expect("representative"),
        reference: own_f64_reference(
            Logistic::<f64>::new(f64::from(mean), f64::from(scale)).expect("representative"),
            true,
        ),
        round_trip_bound: 2.0,
        ulp_limit: 1,
    };
    sweep(&logistic, plan, threads, report);

    let pi = std::f32::consts::PI;
    for (scale, sampled) in [(0.3f32, false), (4.28f32, true)] {
        let trimmed = Subject {
            name: format!(
                "TrimmedLogistic({scale}, [−π, π]) vs its f64 sampler{}",
                if sampled { " (sampled)" } else { "" }
            ),
            sampler: TrimmedLogistic::<f32>::new(scale, -pi, pi).expect("representative"),
            reference: own_f64_reference(
                TrimmedLogistic::<f64>::new(f64::from(scale), f64::from(-pi), f64::from(pi))
                    .expect("representative"),
                false,
            ),
            round_trip_bound: 2.0,
            ulp_limit: 1,
        };
        sweep(
            &trimmed,
            if sampled { &secondary } else { plan },
            threads,
            report,
        );
    }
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
    fn references_agree_with_closed_forms() {
        let e = exponential_reference(2.0);
        assert!((e(0.5) - std::f64::consts::LN_2 / 2.0).abs() <= 1e-16);
        let t = truncated_exponential_reference(1.0, 2.0);
        for u in [1e-30, 0.25, 0.5, 0.75, 1.0 - 1e-7] {
            let x = t(u);
            let cdf = (-x).exp_m1() / (-2.0f64).exp_m1();
            assert!(
                (cdf - u).abs() <= 1e-15 * u.max(1e-300) + 1e-300,
                "{u} {x} {cdf}"
            );
        }
        let tent = tent_reference(1.0);
        assert_eq!(tent(0.5), 0.0);
        assert!((tent(0.125) + 0.5).abs() <= 1e-16);
        assert!((tent(0.875) - 0.5).abs() <= 1e-16);
        assert!((linear_root(0.25, 0.0, 1.0) - 0.5).abs() <= 1e-16);
        let pc = piecewise_constant_reference(&[1.0, 0.0, 3.0], 0.0, 3.0);
        assert_eq!(pc(0.25), 2.0);
        assert_eq!(pc(0.0), 0.0);
    }
}
