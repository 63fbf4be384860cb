//! The 2D warps of mc-hemisphere (and mc-inversion's 2D table) on a dense grid and on the
//! square's boundary lines at full f32 resolution. The subjects, their domains and bounds are
//! the catalogue's ([`catalogue::Warp2D`], [`catalogue::warps::Stressed`]).
//!
//! Inputs, all f32:
//! - the grid `(i/4096, j/4096)`, `0 ≤ i, j < 4096` (512² in `--quick`);
//! - the boundary lines: the first and last 2¹⁶ f32 values of `[0, 1)` (2¹² in `--quick`)
//!   as one coordinate, against the other coordinate at 0, the smallest subnormal,
//!   `MIN_POSITIVE`, 2⁻²⁴, ¼, ½ and its neighbours, ¾, `1 − 2⁻²³` and `ONE_MINUS_EPSILON`;
//! - the four corners: the first and last 256 values in both coordinates (32 in `--quick`).
//!
//! Checks: finite and inside the warp's domain (unit length within 8ε for directions, the
//! hemisphere, the cap, the disk within 4ε, the rectangle); the pdf finite and positive except
//! where the crate documents a zero (the cosine hemisphere on the square's edges u₀ = 0 or
//! u₁ = 0) or +∞ (the lat-long map's pole, u₁ = 0 or subnormal); `sample_with_pdf` agreeing
//! with `pdf(sample)`; the round trip `invert(sample(u))` within the stated bound away from the seam, poles and edges the docs exclude; the error
//! against the f64 warp; and, near the pole, the relative precision of sin θ (the failure of
//! `√(1 − z²)`).

use std::thread;

use mc_core::Float;

use crate::catalogue::{self, warps::EPS, warps::Stressed};

use super::report::{Report, Worst, f32_pair};
use super::sweep::END;

/// The grid, boundary-line and corner inputs.
fn inputs(quick: bool) -> Vec<[f32; 2]> {
    let grid = if quick { 512u32 } else { 4096 };
    let edge = if quick { 1u32 << 12 } else { 1 << 16 };
    let corner = if quick { 32u32 } else { 256 };
    let mut points = Vec::with_capacity((grid * grid) as usize + 24 * edge as usize);
    for j in 0..grid {
        for i in 0..grid {
            points.push([i as f32 / grid as f32, j as f32 / grid as f32]);
        }
    }
    let across = [
        0.0,
        f32::from_bits(1),
        f32::MIN_POSITIVE,
        2f32.powi(-24),
        0.25,
        0.5f32.next_down(),
        0.5,
        0.5f32.next_up(),
        0.75,
        1.0 - 2f32.powi(-23),
        f32::ONE_MINUS_EPSILON,
    ];
    let line = (0..edge).chain(END - edge..END).map(f32::from_bits);
    for a in line {
        for &b in &across {
            points.push([a, b]);
            points.push([b, a]);
        }
    }
    let corners: Vec<f32> = (0..corner)
        .chain(END - corner..END)
        .map(f32::from_bits)
        .collect();
    for &a in &corners {
        for &b in &corners {
            points.push([a, b]);
        }
    }
    points
}

/// The inputs for the pole-precision check: u₀ = k·2⁻²⁴ (k ≤ 4096) and 2⁻ʲ (24 ≤ j ≤ 100).
fn pole_inputs() -> Vec<[f32; 2]> {
    let mut u0: Vec<f32> = (1..=4096).map(|k| k as f32 * 2f32.powi(-24)).collect();
    u0.extend((24..=100).map(|j| 2f32.powi(-j)));
    let mut points = Vec::new();
    for &a in &u0 {
        for b in [0.1f32, 0.3, 0.6, 0.9] {
            points.push([a, b]);
        }
    }
    points
}

#[derive(Clone, Copy, Default)]
struct Stats {
    domain: Worst<[f32; 2]>,
    pdf: Worst<[f32; 2]>,
    documented_zero: u64,
    documented_infinite: u64,
    consistency: Worst<[f32; 2]>,
    round_trip: Worst<[f32; 2]>,
    round_trip_anywhere: Worst<[f32; 2]>,
    accuracy: Worst<[f32; 2]>,
    pole: Worst<[f32; 2]>,
}

impl Stats {
    fn merge(&mut self, o: &Stats) {
        self.domain.merge(&o.domain);
        self.pdf.merge(&o.pdf);
        self.documented_zero += o.documented_zero;
        self.documented_infinite += o.documented_infinite;
        self.consistency.merge(&o.consistency);
        self.round_trip.merge(&o.round_trip);
        self.round_trip_anywhere.merge(&o.round_trip_anywhere);
        self.accuracy.merge(&o.accuracy);
        self.pole.merge(&o.pole);
    }
}

fn check(warp: &Stressed, points: &[[f32; 2]], poles: &[[f32; 2]]) -> Stats {
    let mut st = Stats::default();
    for &u in points {
        let e = (warp.eval)(u);
        let finite = e.point.iter().all(|c| c.is_finite());
        st.domain.flag(!(finite && e.inside), u);
        if e.pdf == 0.0 && (warp.zero_pdf_allowed)(u) {
            st.documented_zero += 1;
        } else if e.pdf == f32::INFINITY && (warp.infinite_pdf_allowed)(u) {
            st.documented_infinite += 1;
        } else {
            st.pdf.flag(!(e.pdf.is_finite() && e.pdf > 0.0), u);
        }
        st.consistency
            .record(e.consistency, warp.consistency_limit, u);
        let error = (f64::from(e.back[0]) - f64::from(u[0]))
            .abs()
            .max((f64::from(e.back[1]) - f64::from(u[1])).abs())
            / EPS;
        if (warp.round_trip_region)(u) {
            st.round_trip.record(error, warp.round_trip_bound, u);
        }
        st.round_trip_anywhere.record(error, f64::INFINITY, u);
        let accuracy = (0..3)
            .map(|k| (e.point[k] - e.reference[k]).abs())
            .fold(0.0, f64::max)
            / EPS;
        st.accuracy.record(accuracy, f64::INFINITY, u);
    }
    if warp.pole {
        for &u in poles {
            let e = (warp.eval)(u);
            let sin32 = e.point[0].hypot(e.point[1]);
            let sin64 = e.reference[0].hypot(e.reference[1]);
            let relative = if sin64 > 0.0 {
                (sin32 - sin64).abs() / sin64 / EPS
            } else {
                f64::NAN
            };
            st.pole.record(relative, 8.0, u);
        }
    }
    st
}

fn run_warp(
    warp: &Stressed,
    points: &[[f32; 2]],
    poles: &[[f32; 2]],
    threads: usize,
    report: &mut Report,
) {
    let threads = threads.max(1);
    let chunk = points.len().div_ceil(threads);
    let parts: Vec<Stats> = thread::scope(|scope| {
        let handles: Vec<_> = points
            .chunks(chunk)
            .enumerate()
            .map(|(k, part)| {
                let poles = if k == 0 { poles } else { &[][..] };
                scope.spawn(move || check(warp, part, poles))
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("warp thread panicked"))
            .collect()
    });
    let mut st = Stats::default();
    for p in &parts {
        st.merge(p);
    }
    let group = "2D warp";
    let name = &warp.name;
    let at = |w: &Worst<[f32; 2]>| w.at.map(f32_pair).unwrap_or_default();
    let at_if = |w: &Worst<[f32; 2]>| {
        if w.violations > 0 {
            at(w)
        } else {
            String::new()
        }
    };
    let ok = |w: &Worst<[f32; 2]>| {
        if w.violations == 0 {
            "ok".to_string()
        } else {
            "FAILED".to_string()
        }
    };
    report.add(
        group,
        name.clone(),
        "finite, inside domain",
        ok(&st.domain),
        at_if(&st.domain),
        "holds",
        st.domain.count,
        st.domain.violations,
    );
    report.add(
        group,
        name.clone(),
        "pdf finite and > 0",
        format!(
            "{} ({} documented zeros on the edges{})",
            ok(&st.pdf),
            st.documented_zero,
            if st.documented_infinite > 0 {
                format!(
                    ", {} documented infinities at the pole",
                    st.documented_infinite
                )
            } else {
                String::new()
            }
        ),
        at_if(&st.pdf),
        "holds",
        st.pdf.count,
        st.pdf.violations,
    );
    report.add(
        group,
        name.clone(),
        "sample_with_pdf vs pdf(sample) (relative)",
        format!("{:.3e}", st.consistency.value),
        if st.consistency.value > 0.0 {
            at(&st.consistency)
        } else {
            String::new()
        },
        format!("{:.1e}", warp.consistency_limit),
        st.consistency.count,
        st.consistency.violations,
    );
    let limit = if warp.round_trip_bound.is_finite() {
        format!("{} ε", warp.round_trip_bound)
    } else {
        "—".to_string()
    };
    report.add(
        group,
        name.clone(),
        "round trip, away from seam/pole/edges (ε)",
        format!("{:.2}", st.round_trip.value),
        at(&st.round_trip),
        limit,
        st.round_trip.count,
        st.round_trip.violations,
    );
    report.add(
        group,
        name.clone(),
        "round trip, everywhere (ε, measured)",
        format!("{:.3e}", st.round_trip_anywhere.value),
        at(&st.round_trip_anywhere),
        "—",
        st.round_trip_anywhere.count,
        0,
    );
    report.add(
        group,
        name.clone(),
        "|f32 − f64 warp| (ε, measured)",
        format!("{:.2}", st.accuracy.value),
        at(&st.accuracy),
        "—",
        st.accuracy.count,
        0,
    );
    if warp.pole {
        report.add(
            group,
            name.clone(),
            "sin θ near the pole, relative (ε)",
            format!("{:.2}", st.pole.value),
            at(&st.pole),
            "8 ε",
            st.pole.count,
            st.pole.violations,
        );
    }
}

/// Runs every 2D warp subject of the catalogue ([`catalogue::Warp2D`]), in catalogue order, and
/// appends the rows.
pub fn run(quick: bool, threads: usize, report: &mut Report) {
    let points = inputs(quick);
    let poles = pole_inputs();
    for (_, warp) in catalogue::warps_2d() {
        for subject in (warp.stressed)() {
            run_warp(&subject, &points, &poles, threads, report);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every subject is evaluated at the centre of the square and lands in its domain.
    #[test]
    fn every_subject_evaluates() {
        let mut names = Vec::new();
        for (_, warp) in catalogue::warps_2d() {
            for subject in (warp.stressed)() {
                let e = (subject.eval)([0.3, 0.6]);
                assert!(e.inside, "{}", subject.name);
                names.push(subject.name);
            }
        }
        assert_eq!(names.len(), 19, "the stress suite's 2D subjects: {names:?}");
    }
}
