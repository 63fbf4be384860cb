//! mc-inversion's normal family, logistics, irregular and bilinear tables: builders and cases.

use super::references::{self, Continuous1D, Swept};
use crate::registry::{Built, CliFloat, Params, continuous, count, list, scalar};
use crate::suite::{Sizes, case, own_cdf};
use mc_core::{Sampler, Vector2};
use mc_inversion::{
    Bilinear, ConditionalBilinear2D, IrregularPiecewiseLinear1D, LogNormal, Logistic, Normal,
    PiecewiseBilinear2D, TrimmedLogistic, WeightedReservoir,
};
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};
use statrs::distribution::ContinuousCDF;

#[cfg(test)]
use super::warps::no_checked;
use super::warps::{Stressed, Warp2D, everywhere, nowhere, planar, warp_2d};
use std::sync::Arc;

pub fn normal<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let normal = Normal::new(scalar::<F>(p, "mean")?, scalar::<F>(p, "sigma")?)
        .map_err(|e| format!("normal: {e}"))?;
    Ok(continuous(normal))
}

pub fn normal_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    [("0", "1", 0.0, 1.0), ("3", "2", 3.0, 2.0)]
        .into_iter()
        .map(|(mean, sigma, m, sd)| {
            let (mut c, b) = case::<F>("normal", &[("mean", mean), ("sigma", sigma)]);
            c.checks.push((own_cdf(&b), s.ks));
            let reference =
                statrs::distribution::Normal::new(m, sd).unwrap_or_else(|e| unreachable!("{e}"));
            c.checks.push((
                Check::Ks {
                    label: format!("statrs Normal({m}, {sd})"),
                    cdf: Arc::new(move |x: F| reference.cdf(x.into_f64())),
                },
                s.ks,
            ));
            c
        })
        .collect()
}

pub fn log_normal<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let log_normal = LogNormal::new(scalar::<F>(p, "mu")?, scalar::<F>(p, "sigma")?)
        .map_err(|e| format!("log-normal: {e}"))?;
    Ok(continuous(log_normal))
}

pub fn log_normal_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("log-normal", &[("mu", "0"), ("sigma", "0.5")]);
    c.checks.push((own_cdf(&b), s.ks));
    let reference =
        statrs::distribution::LogNormal::new(0.0, 0.5).unwrap_or_else(|e| unreachable!("{e}"));
    c.checks.push((
        Check::Ks {
            label: "statrs LogNormal(0, 0.5)".into(),
            cdf: Arc::new(move |x: F| reference.cdf(x.into_f64())),
        },
        s.ks,
    ));
    vec![c]
}

pub fn logistic<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let logistic = Logistic::new(scalar::<F>(p, "mean")?, scalar::<F>(p, "scale")?)
        .map_err(|e| format!("logistic: {e}"))?;
    Ok(continuous(logistic))
}

pub fn logistic_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("logistic", &[("mean", "0"), ("scale", "1")]);
    c.checks.push((own_cdf(&b), s.ks));
    c.checks.push((
        Check::Ks {
            label: "closed form 1/(1 + e^−x)".into(),
            cdf: Arc::new(|x: F| 1.0 / (1.0 + (-x.into_f64()).exp())),
        },
        s.ks,
    ));
    vec![c]
}

pub fn trimmed_logistic<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let trimmed = TrimmedLogistic::new(
        scalar::<F>(p, "scale")?,
        scalar::<F>(p, "min")?,
        scalar::<F>(p, "max")?,
    )
    .map_err(|e| format!("trimmed-logistic: {e}"))?;
    Ok(continuous(trimmed))
}

pub fn trimmed_logistic_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let pi = std::f64::consts::PI;
    let (mut c, b) = case::<F>(
        "trimmed-logistic",
        &[
            ("scale", "0.3"),
            ("min", "-3.141592653589793"),
            ("max", "3.141592653589793"),
        ],
    );
    c.checks.push((own_cdf(&b), s.ks));
    let logistic = |x: f64| 1.0 / (1.0 + (-x / 0.3).exp());
    let (low, high) = (logistic(-pi), logistic(pi));
    c.checks.push((
        Check::Ks {
            label: "closed form".into(),
            cdf: Arc::new(move |x: F| {
                ((logistic(x.into_f64().clamp(-pi, pi)) - low) / (high - low)).clamp(0.0, 1.0)
            }),
        },
        s.ks,
    ));
    vec![c]
}

pub fn irregular_piecewise_linear<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let table =
        IrregularPiecewiseLinear1D::new(&list::<F>(p, "positions")?, &list::<F>(p, "values")?)
            .map_err(|e| format!("irregular-piecewise-linear: {e}"))?;
    Ok(continuous(table))
}

pub fn irregular_piecewise_linear_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let positions = [-1.0, -0.5, 0.25, 0.3, 2.0];
    let values = [0.0, 2.0, 1.0, 0.0, 3.0];
    let (mut c, b) = case::<F>(
        "irregular-piecewise-linear",
        &[("positions", "-1,-0.5,0.25,0.3,2"), ("values", "0,2,1,0,3")],
    );
    c.checks.push((own_cdf(&b), s.ks));
    // Independently: trapezoids, and within a segment the integral of a linear density.
    let areas: Vec<f64> = (0..4)
        .map(|i| 0.5 * (values[i] + values[i + 1]) * (positions[i + 1] - positions[i]))
        .collect();
    let total: f64 = areas.iter().sum();
    c.checks.push((
        Check::Ks {
            label: "independent cdf".into(),
            cdf: Arc::new(move |x: F| {
                let x = x.into_f64();
                let mut below = 0.0;
                for i in 0..4 {
                    let (a, b) = (positions[i], positions[i + 1]);
                    if x >= b {
                        below += areas[i];
                    } else if x > a {
                        let t = x - a;
                        let slope = (values[i + 1] - values[i]) / (b - a);
                        below += values[i] * t + 0.5 * slope * t * t;
                        break;
                    } else {
                        break;
                    }
                }
                (below / total).clamp(0.0, 1.0)
            }),
        },
        s.ks,
    ));
    vec![c]
}

pub fn bilinear<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let corners = list::<F>(p, "corners")?;
    let corners: [F; 4] = corners
        .as_slice()
        .try_into()
        .map_err(|_| format!("--corners: {} values, not 4", corners.len()))?;
    let bilinear = Bilinear::new(corners).map_err(|e| format!("bilinear: {e}"))?;
    Ok(Built::of(DynSampler::planar(bilinear)))
}

pub fn bilinear_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>("bilinear", &[("corners", "0,1,3,0.5")]);
    c.checks.push((
        Check::Grid(Domain::rectangle((0.0, 1.0), (0.0, 1.0), 12, 12)),
        s.chi2,
    ));
    vec![c]
}

pub fn piecewise_bilinear_2d<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let table = PiecewiseBilinear2D::new(
        &list::<F>(p, "values")?,
        count(p, "columns")?,
        count(p, "rows")?,
        [F::ZERO; 2],
        [F::ONE; 2],
    )
    .map_err(|e| format!("piecewise-bilinear-2d: {e}"))?;
    Ok(Built::of(DynSampler::planar(table)))
}

pub fn piecewise_bilinear_2d_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    // 4 × 3 nodes (3 × 2 cells) with a zero node and a zero-mass corner cell.
    let (mut c, _) = case::<F>(
        "piecewise-bilinear-2d",
        &[
            ("values", "0,1,2,0,3,1,0.5,2,5,0,1,2"),
            ("columns", "4"),
            ("rows", "3"),
        ],
    );
    c.checks.push((
        Check::Grid(Domain::rectangle((0.0, 1.0), (0.0, 1.0), 12, 8)),
        s.chi2,
    ));
    vec![c]
}

/// A conditional table with one parameter: slices at θ = 0, 1, 2 of a 3 × 3-node table each,
/// sampled at `--theta` (between slices, the blend Mitsuba's `Marginal2D<1>` uses).
pub fn conditional_bilinear_2d<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let values = list::<F>(p, "values")?;
    let theta = scalar::<F>(p, "theta")?;
    let parameters: Vec<F> = (0..values.len() / 9)
        .map(|i| F::from_f64(i as f64))
        .collect();
    let table = ConditionalBilinear2D::<F, 1>::new(
        &values,
        3,
        3,
        [F::ZERO; 2],
        [F::ONE; 2],
        [&parameters[..]],
    )
    .map_err(|e| format!("conditional-bilinear-2d: {e}"))?;
    let table = Arc::new(table);
    let for_pdf = table.clone();
    Ok(Built::of(DynSampler::new(
        2,
        move |u: &[F]| {
            let p = Sampler::sample(&table.at([theta]), [u[0], u[1]]);
            Point::Planar(p.x(), p.y())
        },
        move |x| match x {
            Point::Planar(a, b) => Sampler::pdf(&for_pdf.at([theta]), F::Vec2::new(a, b)),
            _ => F::ZERO,
        },
    )))
}

pub fn conditional_bilinear_2d_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    // Three slices of 3 × 3 nodes, one with a zero corner; θ on a slice and between two.
    let values = "1,2,3,0,1,2,4,1,0.5,\
                  0,1,0,2,5,2,0,1,0,\
                  3,3,3,3,3,3,3,3,3";
    ["1", "0.3", "1.75"]
        .iter()
        .map(|&theta| {
            let (mut c, _) = case::<F>(
                "conditional-bilinear-2d",
                &[("values", values), ("theta", theta)],
            );
            c.checks.push((
                Check::Grid(Domain::rectangle((0.0, 1.0), (0.0, 1.0), 8, 8)),
                s.chi2,
            ));
            c
        })
        .collect()
}

/// Streaming selection over `--weights`: one canonical uniform per item offered, the selected
/// item's index as the sample, its probability wᵢ/Σw as the pmf.
pub fn weighted_reservoir<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let weights = list::<F>(p, "weights")?;
    let total: f64 = weights.iter().map(|w| w.into_f64()).sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(format!(
            "weighted-reservoir: the weights sum to {total}: it must be finite and > 0"
        ));
    }
    let pmf: Vec<f64> = weights.iter().map(|w| w.into_f64() / total).collect();
    let for_pdf = pmf.clone();
    let count = weights.len();
    Ok(Built {
        sampler: DynSampler::new(
            count,
            move |u: &[F]| {
                let mut reservoir = WeightedReservoir::<usize, F>::new();
                for (i, (&w, &u)) in weights.iter().zip(u).enumerate() {
                    if reservoir.add(i, w, u).is_err() {
                        return Point::Index(usize::MAX);
                    }
                }
                Point::Index(reservoir.selected().copied().unwrap_or(usize::MAX))
            },
            move |x| match x {
                Point::Index(i) if i < for_pdf.len() => F::from_f64(for_pdf[i]),
                _ => F::ZERO,
            },
        ),
        cdf: None,
        pmf: Some(pmf),
        points: None,
        continuous: None,
        sweeper: None,
    })
}

pub fn weighted_reservoir_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let weights = [3.0, 0.0, 1.0, 0.25, 5.0, 2.0];
    let total: f64 = weights.iter().sum();
    let (mut c, _) = case::<F>("weighted-reservoir", &[("weights", "3,0,1,0.25,5,2")]);
    c.checks.push((
        Check::Indices {
            label: "weights".into(),
            probabilities: weights.iter().map(|w| w / total).collect(),
        },
        s.chi2 / 10,
    ));
    vec![c]
}

// --- the continuous 1D samplers' generic checks and sweep subjects ---------------------------

/// The normal's generic checks and sweep (against its own f64 sampler).
pub const NORMAL_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("mean", "0"), ("sigma", "1")],
        &[("mean", "1"), ("sigma", "2")],
    ],
    swept: || {
        vec![Swept::new(
            "Normal(1, 2) vs its f64 sampler",
            &[("mean", "1"), ("sigma", "2")],
            false,
            |p| references::own_f64("normal", p, true),
        )]
    },
    ulp_limit: 1,
};

/// The log-normal's generic checks and sweep (always sampled, against its own f64 sampler).
pub const LOG_NORMAL_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[&[("mu", "0"), ("sigma", "0.5")]],
    swept: || {
        vec![Swept::new(
            "LogNormal(0, 0.5) vs its f64 sampler (sampled)",
            &[("mu", "0"), ("sigma", "0.5")],
            true,
            |p| references::own_f64("log-normal", p, true),
        )]
    },
    ulp_limit: 1,
};

/// The logistic's generic checks and sweep (against its own f64 sampler).
pub const LOGISTIC_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("mean", "0"), ("scale", "1")],
        &[("mean", "0.5"), ("scale", "0.3")],
    ],
    swept: || {
        vec![Swept::new(
            "Logistic(0.5, 0.3) vs its f64 sampler",
            &[("mean", "0.5"), ("scale", "0.3")],
            false,
            |p| references::own_f64("logistic", p, true),
        )]
    },
    ulp_limit: 1,
};

/// The trimmed logistic's generic checks and sweep at pbrt's hair parameters (the wide lobe
/// always sampled), against its own f64 sampler.
pub const TRIMMED_LOGISTIC_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[&[
        ("scale", "0.3"),
        ("min", "-3.1415927"),
        ("max", "3.1415927"),
    ]],
    swept: || {
        let pi = format!("{:?}", std::f32::consts::PI);
        let minus_pi = format!("{:?}", -std::f32::consts::PI);
        ["0.3", "4.28"]
            .into_iter()
            .map(|scale| {
                let sampled = scale != "0.3";
                Swept::new(
                    &format!(
                        "TrimmedLogistic({scale}, [−π, π]) vs its f64 sampler{}",
                        if sampled { " (sampled)" } else { "" }
                    ),
                    &[("scale", scale), ("min", &minus_pi), ("max", &pi)],
                    sampled,
                    |p| references::own_f64("trimmed-logistic", p, false),
                )
            })
            .collect()
    },
    ulp_limit: 1,
};

/// The irregular piecewise-linear table's generic checks (not swept).
pub const IRREGULAR_PIECEWISE_LINEAR_1D: Continuous1D = Continuous1D {
    round_trip_bound: 4.0,
    checked: &[&[("positions", "-1,-0.5,0.25,0.3,2"), ("values", "0,2,1,0,3")]],
    swept: Vec::new,
    ulp_limit: 1,
};

// --- the 2D hooks: stress subjects only (the generic checks know directions and uniform
// disks) ------------------------------------------------------------------------------------

/// The bilinear patch's [`Warp2D`].
pub const BILINEAR_2D: Warp2D = warp_2d!(no_checked, bilinear_stressed);
/// The piecewise-bilinear table's [`Warp2D`].
pub const PIECEWISE_BILINEAR_2D_2D: Warp2D = warp_2d!(no_checked, piecewise_bilinear_2d_stressed);

/// In the closed unit square.
fn in_unit_square(p: mc_core::glam::Vec2) -> bool {
    (0.0..=1.0).contains(&p.x) && (0.0..=1.0).contains(&p.y)
}

/// The validation row's corners (a zero corner at the origin); no round-trip bound is stated,
/// so the round trip is measured only.
fn bilinear_stressed() -> Vec<Stressed> {
    let corners = [0.0, 1.0, 3.0, 0.5];
    let b32 = Bilinear::<f32>::new(corners.map(|c| c as f32)).expect("valid corners");
    let b64 = Bilinear::<f64>::new(corners).expect("valid corners");
    vec![Stressed {
        name: "Bilinear(corners 0, 1, 3, 0.5)".into(),
        eval: planar(b32, b64, in_unit_square),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: everywhere,
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    }]
}

/// The validation row's 4 × 3 nodes (a zero node, a zero-mass corner cell), measured only.
fn piecewise_bilinear_2d_stressed() -> Vec<Stressed> {
    let values = [0.0, 1.0, 2.0, 0.0, 3.0, 1.0, 0.5, 2.0, 5.0, 0.0, 1.0, 2.0];
    let values32 = values.map(|v| v as f32);
    let t32 =
        PiecewiseBilinear2D::<f32>::new(&values32, 4, 3, [0.0; 2], [1.0; 2]).expect("valid table");
    let t64 =
        PiecewiseBilinear2D::<f64>::new(&values, 4, 3, [0.0; 2], [1.0; 2]).expect("valid table");
    vec![Stressed {
        name: "PiecewiseBilinear2D(4×3 nodes, a zero node and cell)".into(),
        eval: planar(t32, t64, in_unit_square),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: everywhere,
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    }]
}
