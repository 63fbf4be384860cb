//! The harness end to end: quadrature of the cells, binning, Holm's verdicts, mutants, artefacts.
use super::*;
use crate::report::{table, write_csv};

fn cosine<F: Float>(scale: f64) -> DynSampler<F> {
    use mc_core::{Sampler, Vector3};
    DynSampler::new(
        2,
        |u: &[F]| {
            let d = Sampler::<F>::sample(&mc_hemisphere::CosineHemisphere, [u[0], u[1]]);
            Point::Direction(d.x(), d.y(), d.z())
        },
        move |x| match x {
            Point::Direction(_, _, z) if z >= F::ZERO => z * F::INV_PI * F::from_f64(scale),
            _ => F::ZERO,
        },
    )
}

fn quadrature_sums_to_one<F: Float>() {
    let layout = Domain::hemisphere(6, 8);
    let p = layout.cell_probabilities(&cosine::<F>(1.0));
    let total: f64 = p.iter().sum();
    assert!((total - 1.0).abs() <= 1e-6, "{total}");
    // The lower hemisphere's band is exactly zero, and so is the outside cell.
    assert!(p[..8].iter().all(|&q| q == 0.0) && p[p.len() - 1] == 0.0);
    // A band of the cosine lobe in z ∈ [a, b] has probability b² − a², shared by 8 slices.
    let (a, b) = (2.0 / 6.0, 3.0 / 6.0);
    let cell = p[8 + 2 * 8];
    assert!((cell - (b * b - a * a) / 8.0).abs() <= 1e-7, "{cell}");
}

#[test]
fn cell_probabilities_of_the_cosine_lobe() {
    quadrature_sums_to_one::<f32>();
    quadrature_sums_to_one::<f64>();
}

#[test]
fn disk_and_rect_cells() {
    let uniform_disk = DynSampler::<f64>::new(
        2,
        |_| Point::Planar(0.0, 0.0),
        |x| match x {
            Point::Planar(a, b) if a * a + b * b <= 1.0 => std::f64::consts::FRAC_1_PI,
            _ => 0.0,
        },
    );
    let layout = Domain::Disk {
        r2_bins: 4,
        phi_bins: 4,
    };
    let p = layout.cell_probabilities(&uniform_disk);
    // (r², φ) is equal-area: every cell has probability 1/16.
    for &q in &p[..16] {
        assert!((q - 1.0 / 16.0).abs() <= 1e-9, "{q}");
    }
    assert_eq!(layout.cell_of(&Point::Planar(0.0f64, 0.0)), 0);
    assert_eq!(layout.cell_of(&Point::Planar(0.0f64, 1.5)), 16);
    // A few ulps past the rim (f32 rounding of a rim sample) is the last ring, not outside.
    assert_eq!(layout.cell_of(&Point::Planar(1.000_000_1_f32, 0.0)), 3);
    assert_eq!(layout.cell_of(&Point::Planar(1.000_01_f32, 0.0)), 16);
    assert_eq!(layout.cell_of(&Point::Planar(f64::NAN, 0.0)), 16);
    // φ just below 2π lands in the last slice; r² = 1 in the last ring.
    assert_eq!(layout.cell_of(&Point::Planar(1.0f64, -1e-12)), 3 * 4 + 3);
    let rect = Domain::Rect {
        x: (0.0, 1.0),
        y: (0.0, 1.0),
        nx: 2,
        ny: 2,
    };
    assert_eq!(rect.cell_of(&Point::Planar(0.75f32, 0.25)), 1);
    assert_eq!(rect.cell_of(&Point::Planar(1.0f32, 1.0)), 3);
    assert_eq!(rect.cell_of(&Point::Planar(-0.1f32, 0.5)), 4);
}

#[test]
fn sphere_cells_near_the_pole_keep_their_precision() {
    // A direction 2e-6 from the pole in f32: z rounds to 1 − 0 or 1 − 6e-8 steps, but the
    // bin uses (x² + y²)/(1 + z).
    let layout = Domain::Sphere {
        z_edges: vec![-1.0, 1.0 - 1e-11, 1.0 - 4e-12, 1.0],
        phi_bins: 1,
    };
    let s = (2.0f64 * 5e-12).sqrt() as f32; // 1 − z = s²/2 ≈ 5e-12
    let p = Point::Direction(s, 0.0f32, 1.0f32);
    assert_eq!(layout.cell_of(&p), 1);
}

fn row(p: f64, mutant: bool) -> Row {
    Row {
        sampler: "s".into(),
        params: "-".into(),
        precision: "f64",
        test: "t".into(),
        n: 10,
        statistic: 0.0,
        p_value: p,
        mutant,
        histogram: Histogram::default(),
        verdict: String::new(),
        failed: false,
    }
}

#[test]
fn holm_verdicts_and_mutants() {
    // Four real tests: 0.002 ≤ 0.01/4 fails; 0.004 × 3 = 0.012 > 0.01 passes, and so does the rest.
    let mut rows = vec![
        row(0.002, false),
        row(0.004, false),
        row(0.5, false),
        row(0.9, false),
    ];
    rows.push(row(0.0024, true)); // ≤ α/m = 0.0025: rejected, which is a pass
    rows.push(row(0.003, true)); // above it: the mutant slipped through, a failure
    decide(&mut rows);
    let failed: Vec<bool> = rows.iter().map(|r| r.failed).collect();
    assert_eq!(failed, [true, false, false, false, false, true]);
    assert_eq!(rows[4].verdict, "PASS (mutant rejected)");
    let t = table(&rows);
    assert_eq!(t.lines().count(), 8);
    assert!(t.lines().nth(1).is_some_and(|l| l.starts_with("|--")));
}

fn end_to_end<F: Float + 'static>() {
    let mk = |scale: f64, mutant: bool| Case {
        name: format!("cosine ×{scale}"),
        params: "-".into(),
        sampler: cosine::<F>(scale),
        checks: vec![(Check::Grid(Domain::hemisphere(4, 4)), 200_000)],
        second_level: Vec::new(),
        mutant,
    };
    let mut rows = run_jobs(
        jobs(
            vec![mk(1.0, false), mk(1.0 / 1.03, true), mk(0.9, false)],
            7,
        ),
        2,
    );
    decide(&mut rows);
    assert!(!rows[0].failed, "{:?}", rows[0]);
    assert!(
        rows[1].p_value <= 1e-6 && !rows[1].failed,
        "the 1/1.03 mutant is rejected: {}",
        rows[1].p_value
    );
    assert!(
        rows[2].failed && rows[2].p_value <= 1e-20,
        "{}",
        rows[2].p_value
    );
    let dir = std::env::temp_dir().join(format!("xtask-unit-{}-{}", F::NAME, std::process::id()));
    let csv = write_csv(&rows[2], &dir).expect("csv written");
    #[cfg(feature = "plots")]
    {
        let svg = crate::plot::write_svg(&rows[2], &dir).expect("svg written");
        assert!(
            std::fs::read_to_string(&svg)
                .expect("svg readable")
                .contains("<svg")
        );
    }
    let body = std::fs::read_to_string(&csv).expect("csv readable");
    assert_eq!(body.lines().count(), 1 + Domain::hemisphere(4, 4).cells());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_wrong_pdf_fails_and_a_right_one_passes() {
    end_to_end::<f32>();
    end_to_end::<f64>();
}
