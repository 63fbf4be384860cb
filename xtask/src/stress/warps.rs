//! The 2D warps of mc-hemisphere (and mc-inversion's 2D table) on a dense grid and on the
//! square's boundary lines at full f32 resolution.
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
//! u₁ = 0); `sample_with_pdf` agreeing with `pdf(sample)`; the round trip `invert(sample(u))`
//! within the stated bound away from the seam, poles and edges the docs exclude; the error
//! against the f64 warp; and, near the pole, the relative precision of sin θ (the failure of
//! `√(1 − z²)`).

use std::thread;

use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};
use mc_core::{Float, Sampler};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, PolarDisk, UniformCone, UniformHemisphere,
    UniformSphere,
};
use mc_inversion::PiecewiseConstant2D;

use super::report::{Report, Worst, f32_pair};
use super::sweep::END;

const EPS: f64 = f32::EPSILON as f64;
/// How far from the seam, the poles and the edges the round-trip bound applies.
const MARGIN: f32 = 1.0 / 256.0;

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

/// What one evaluation of a warp at an f32 input gives.
struct Evaluation {
    /// The f32 sample, widened (disk points have z = 0).
    point: [f64; 3],
    /// Inside the warp's domain.
    inside: bool,
    /// `pdf(sample(u))`.
    pdf: f32,
    /// The relative difference of `sample_with_pdf` from `(sample, pdf(sample))` (∞ if the
    /// points differ).
    consistency: f64,
    /// `invert(sample(u))`.
    back: [f32; 2],
    /// The f64 warp at the same input.
    reference: [f64; 3],
}

/// One warp under test.
struct Warp<'a> {
    name: String,
    eval: Box<dyn Fn([f32; 2]) -> Evaluation + Sync + 'a>,
    /// Where the pdf may be 0 (documented).
    zero_pdf_allowed: fn([f32; 2]) -> bool,
    /// Where the round-trip bound applies.
    round_trip_region: fn([f32; 2]) -> bool,
    /// The round-trip bound in ε = 2⁻²³ (∞: measured only).
    round_trip_bound: f64,
    /// The allowed relative mismatch of `sample_with_pdf`'s density.
    consistency_limit: f64,
    /// Whether the pole-precision check applies (poles at u₀ → 0).
    pole: bool,
}

#[derive(Clone, Copy, Default)]
struct Stats {
    domain: Worst<[f32; 2]>,
    pdf: Worst<[f32; 2]>,
    documented_zero: u64,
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
        self.consistency.merge(&o.consistency);
        self.round_trip.merge(&o.round_trip);
        self.round_trip_anywhere.merge(&o.round_trip_anywhere);
        self.accuracy.merge(&o.accuracy);
        self.pole.merge(&o.pole);
    }
}

fn check(warp: &Warp<'_>, points: &[[f32; 2]], poles: &[[f32; 2]]) -> Stats {
    let mut st = Stats::default();
    for &u in points {
        let e = (warp.eval)(u);
        let finite = e.point.iter().all(|c| c.is_finite());
        st.domain.flag(!(finite && e.inside), u);
        if e.pdf == 0.0 && (warp.zero_pdf_allowed)(u) {
            st.documented_zero += 1;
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
    warp: &Warp<'_>,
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
            "{} ({} documented zeros on the edges)",
            ok(&st.pdf),
            st.documented_zero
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

fn v3(v: Vec3) -> [f64; 3] {
    [f64::from(v.x), f64::from(v.y), f64::from(v.z)]
}
fn d3(v: DVec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}
fn v2(v: Vec2) -> [f64; 3] {
    [f64::from(v.x), f64::from(v.y), 0.0]
}
fn d2(v: DVec2) -> [f64; 3] {
    [v.x, v.y, 0.0]
}
fn widen(u: [f32; 2]) -> [f64; 2] {
    [f64::from(u[0]), f64::from(u[1])]
}
fn unit(v: Vec3) -> bool {
    (f64::from(v.length_squared()) - 1.0).abs() <= 8.0 * EPS
}
fn relative(a: f32, b: f32) -> f64 {
    if a == b {
        0.0
    } else {
        (f64::from(a) - f64::from(b)).abs() / f64::from(a.abs().max(b.abs()))
    }
}

/// A direction warp available in both precisions.
fn direction<'a, S32, S64>(
    s32: &'a S32,
    s64: &'a S64,
    domain: impl Fn(Vec3) -> bool + Sync + 'a,
) -> Box<dyn Fn([f32; 2]) -> Evaluation + Sync + 'a>
where
    S32: Sampler<f32, Uniform = [f32; 2], Point = Vec3> + Sync,
    S64: Sampler<f64, Uniform = [f64; 2], Point = DVec3> + Sync,
{
    Box::new(move |u| {
        let w = s32.sample(u);
        let (w2, p2) = s32.sample_with_pdf(u);
        let pdf = s32.pdf(w);
        Evaluation {
            point: v3(w),
            inside: unit(w) && domain(w),
            pdf,
            consistency: if w2 == w {
                relative(p2, pdf)
            } else {
                f64::INFINITY
            },
            back: s32.invert(w),
            reference: d3(s64.sample(widen(u))),
        }
    })
}

/// A disk or rectangle warp available in both precisions.
fn planar<'a, S32, S64>(
    s32: &'a S32,
    s64: &'a S64,
    domain: impl Fn(Vec2) -> bool + Sync + 'a,
) -> Box<dyn Fn([f32; 2]) -> Evaluation + Sync + 'a>
where
    S32: Sampler<f32, Uniform = [f32; 2], Point = Vec2> + Sync,
    S64: Sampler<f64, Uniform = [f64; 2], Point = DVec2> + Sync,
{
    Box::new(move |u| {
        let p = s32.sample(u);
        let (p2, pdf2) = s32.sample_with_pdf(u);
        let pdf = s32.pdf(p);
        Evaluation {
            point: v2(p),
            inside: domain(p),
            pdf,
            consistency: if p2 == p {
                relative(pdf2, pdf)
            } else {
                f64::INFINITY
            },
            back: s32.invert(p),
            reference: d2(s64.sample(widen(u))),
        }
    })
}

fn away_from_seam_and_pole(u: [f32; 2]) -> bool {
    u[0] >= MARGIN && u[1] >= MARGIN && u[1] <= 1.0 - MARGIN
}
fn away_from_seam_and_poles(u: [f32; 2]) -> bool {
    away_from_seam_and_pole(u) && u[0] <= 1.0 - MARGIN
}
fn away_from_edges_and_centre(u: [f32; 2]) -> bool {
    let inner = |x: f32| (MARGIN..=1.0 - MARGIN).contains(&x);
    inner(u[0]) && inner(u[1]) && ((u[0] - 0.5).abs() >= MARGIN || (u[1] - 0.5).abs() >= MARGIN)
}
fn on_an_edge_at_zero(u: [f32; 2]) -> bool {
    u[0] == 0.0 || u[1] == 0.0
}
fn nowhere(_: [f32; 2]) -> bool {
    false
}
fn everywhere(_: [f32; 2]) -> bool {
    true
}

/// Runs every warp and appends the rows.
pub fn run(quick: bool, threads: usize, report: &mut Report) {
    let points = inputs(quick);
    let poles = pole_inputs();
    let in_disk = |p: Vec2| {
        f64::from(p.x) * f64::from(p.x) + f64::from(p.y) * f64::from(p.y) <= 1.0 + 4.0 * EPS
    };

    let hemisphere = |w: Vec3| w.z >= 0.0;
    let warps_hemi = [
        Warp {
            name: "UniformHemisphere".into(),
            eval: direction(&UniformHemisphere, &UniformHemisphere, hemisphere),
            zero_pdf_allowed: nowhere,
            round_trip_region: away_from_seam_and_pole,
            round_trip_bound: 4.0,
            consistency_limit: 0.0,
            pole: true,
        },
        Warp {
            name: "CosineHemisphere".into(),
            eval: direction(&CosineHemisphere, &CosineHemisphere, hemisphere),
            zero_pdf_allowed: on_an_edge_at_zero,
            round_trip_region: away_from_edges_and_centre,
            round_trip_bound: 8.0,
            consistency_limit: 0.0,
            pole: false,
        },
        Warp {
            name: "UniformSphere".into(),
            eval: direction(&UniformSphere, &UniformSphere, |_| true),
            zero_pdf_allowed: nowhere,
            round_trip_region: away_from_seam_and_poles,
            round_trip_bound: 4.0,
            consistency_limit: 0.0,
            pole: true,
        },
    ];
    for w in &warps_hemi {
        run_warp(w, &points, &poles, threads, report);
    }

    let exponent = 20.0f32;
    let lobe32 = CosinePowerLobe::<f32>::new(exponent).expect("valid exponent");
    let lobe64 = CosinePowerLobe::<f64>::new(f64::from(exponent)).expect("valid exponent");
    let lobe = Warp {
        name: format!("CosinePowerLobe({exponent})"),
        eval: direction(&lobe32, &lobe64, hemisphere),
        zero_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 8.0,
        consistency_limit: 64.0 * EPS * f64::from(exponent),
        pole: true,
    };
    run_warp(&lobe, &points, &poles, threads, report);

    let theta = 0.3f32;
    let cone32 = UniformCone::<f32>::from_half_angle(theta).expect("valid aperture");
    let cone64 = UniformCone::<f64>::from_half_angle(f64::from(theta)).expect("valid aperture");
    let cone = Warp {
        name: format!("UniformCone(θmax = {theta})"),
        eval: direction(&cone32, &cone64, |w| cone32.contains(w)),
        zero_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 8.0,
        consistency_limit: 0.0,
        pole: true,
    };
    run_warp(&cone, &points, &poles, threads, report);

    let disks = [
        Warp {
            name: "ConcentricDisk".into(),
            eval: planar(&ConcentricDisk, &ConcentricDisk, in_disk),
            zero_pdf_allowed: nowhere,
            round_trip_region: away_from_edges_and_centre,
            round_trip_bound: 4.0,
            consistency_limit: 0.0,
            pole: false,
        },
        Warp {
            name: "PolarDisk".into(),
            eval: planar(&PolarDisk, &PolarDisk, in_disk),
            zero_pdf_allowed: nowhere,
            round_trip_region: away_from_seam_and_pole,
            round_trip_bound: 4.0,
            consistency_limit: 0.0,
            pole: false,
        },
    ];
    for w in &disks {
        run_warp(w, &points, &poles, threads, report);
    }

    // An 8 × 6 environment map with zero cells and rows over [0, 2] × [−1, 1].
    let (width, height) = (8usize, 6usize);
    let values: Vec<f32> = (0..width * height)
        .map(|k| {
            if k % 7 == 3 || k / width == 2 {
                0.0
            } else {
                1.0 + (k % 5) as f32
            }
        })
        .collect();
    let values64: Vec<f64> = values.iter().map(|&v| f64::from(v)).collect();
    let map32 = PiecewiseConstant2D::<f32>::new(&values, width, height, [0.0, -1.0], [2.0, 1.0])
        .expect("valid map");
    let map64 = PiecewiseConstant2D::<f64>::new(&values64, width, height, [0.0, -1.0], [2.0, 1.0])
        .expect("valid map");
    let map = Warp {
        name: "PiecewiseConstant2D(8×6, zero cells and row, on [0,2]×[−1,1])".into(),
        eval: planar(&map32, &map64, |p| {
            (0.0..=2.0).contains(&p.x) && (-1.0..=1.0).contains(&p.y)
        }),
        zero_pdf_allowed: nowhere,
        round_trip_region: everywhere,
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    };
    run_warp(&map, &points, &poles, threads, report);
}
