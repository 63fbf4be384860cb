//! mc-inversion's samplers: builders and validation cases, the 1D samplers' [`Continuous1D`]
//! hooks and the 2D table's [`Warp2D`].

use super::references::{self, Continuous1D, Swept};
#[cfg(test)]
use super::warps::no_checked;
use super::warps::{Stressed, Warp2D, everywhere, nowhere, planar, warp_2d};
use crate::registry::{Built, CliFloat, Params, continuous, count, list, scalar, scalar_or};
use crate::suite::{Sizes, case, own_cdf};
use mc_inversion::{
    AliasTable, DiscreteSampler, Exponential, Linear, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, PowerLaw, Tent, TruncatedExponential,
};
use mc_validate::Domain;
use mc_validate::erased::DynSampler;
use mc_validate::suite::{Case, Check};
use statrs::distribution::ContinuousCDF;
use std::fmt::Display;
use std::sync::Arc;

fn error(name: &str) -> impl Fn(&dyn Display) -> String + '_ {
    move |e| format!("{name}: {e}")
}

pub fn exponential<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("exponential");
    Ok(continuous(
        Exponential::new(scalar::<F>(p, "rate")?).map_err(|x| e(&x))?,
    ))
}

pub fn exponential_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("exponential", &[("rate", "2")]);
    c.checks.push((own_cdf(&b), s.ks));
    let exp = statrs::distribution::Exp::new(2.0).unwrap_or_else(|e| unreachable!("{e}"));
    c.checks.push((
        Check::Ks {
            label: "statrs Exp(2)".into(),
            cdf: Arc::new(move |x: F| exp.cdf(x.into_f64())),
        },
        s.ks,
    ));
    c.second_level.push((0, s.seeds, s.per_seed));
    let (mut slow, b) = case::<F>("exponential", &[("rate", "1e-3")]);
    slow.checks.push((own_cdf(&b), s.ks));
    vec![c, slow]
}

pub fn power_law<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("power-law");
    Ok(continuous(
        PowerLaw::new(scalar::<F>(p, "exponent")?).map_err(|x| e(&x))?,
    ))
}

pub fn power_law_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("power-law", &[("exponent", "0.5")]);
    c.checks.push((own_cdf(&b), s.ks));
    // Beta(a, 1) is the power law of exponent a.
    let beta = statrs::distribution::Beta::new(0.5, 1.0).unwrap_or_else(|e| unreachable!("{e}"));
    c.checks.push((
        Check::Ks {
            label: "statrs Beta(0.5, 1)".into(),
            cdf: Arc::new(move |x: F| beta.cdf(x.into_f64())),
        },
        s.ks,
    ));
    c.second_level.push((0, s.seeds, s.per_seed));
    let (mut steep, b) = case::<F>("power-law", &[("exponent", "3.7")]);
    steep.checks.push((own_cdf(&b), s.ks));
    let beta = statrs::distribution::Beta::new(f64::from(3.7f32), 1.0)
        .unwrap_or_else(|e| unreachable!("{e}"));
    steep.checks.push((
        Check::Ks {
            label: "statrs Beta(3.7, 1)".into(),
            cdf: Arc::new(move |x: F| beta.cdf(x.into_f64())),
        },
        s.ks,
    ));
    vec![c, steep]
}

pub fn truncated_exponential<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("truncated-exponential");
    Ok(continuous(
        TruncatedExponential::new(scalar::<F>(p, "rate")?, scalar::<F>(p, "max")?)
            .map_err(|x| e(&x))?,
    ))
}

pub fn truncated_exponential_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("truncated-exponential", &[("rate", "1.5"), ("max", "2")]);
    c.checks.push((own_cdf(&b), s.ks));
    let (rate, max) = (1.5f64, 2.0f64);
    c.checks.push((
        Check::Ks {
            label: "closed form".into(),
            cdf: Arc::new(move |x: F| {
                let x = x.into_f64().clamp(0.0, max);
                (-rate * x).exp_m1() / (-rate * max).exp_m1()
            }),
        },
        s.ks,
    ));
    vec![c]
}

pub fn linear<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("linear");
    Ok(continuous(
        Linear::new(scalar::<F>(p, "a")?, scalar::<F>(p, "b")?).map_err(|x| e(&x))?,
    ))
}

pub fn linear_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    [[("a", "1"), ("b", "3")], [("a", "0"), ("b", "1")]]
        .iter()
        .map(|pairs| {
            let (mut c, b) = case::<F>("linear", pairs);
            c.checks.push((own_cdf(&b), s.ks));
            c
        })
        .collect()
}

pub fn tent<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("tent");
    Ok(continuous(
        Tent::new(scalar::<F>(p, "radius")?).map_err(|x| e(&x))?,
    ))
}

pub fn tent_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, b) = case::<F>("tent", &[("radius", "2")]);
    c.checks.push((own_cdf(&b), s.ks));
    c.checks.push((
        Check::Ks {
            label: "closed form".into(),
            cdf: Arc::new(|x: F| {
                let t = (x.into_f64() / 2.0).clamp(-1.0, 1.0);
                if t < 0.0 {
                    0.5 * (1.0 + t) * (1.0 + t)
                } else {
                    1.0 - 0.5 * (1.0 - t) * (1.0 - t)
                }
            }),
        },
        s.ks,
    ));
    vec![c]
}

pub fn piecewise_constant<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("piecewise-constant");
    Ok(continuous(
        PiecewiseConstant1D::new(
            &list::<F>(p, "values")?,
            scalar_or(p, "min", F::ZERO)?,
            scalar_or(p, "max", F::ONE)?,
        )
        .map_err(|x| e(&x))?,
    ))
}

/// The independent CDF of a piecewise-constant density over [min, max] (computed here in f64).
fn piecewise_constant_cdf(
    values: &[f64],
    min: f64,
    max: f64,
) -> impl Fn(f64) -> f64 + Send + Sync + 'static {
    let n = values.len();
    let total: f64 = values.iter().sum();
    let mut prefix = vec![0.0];
    for v in values {
        prefix.push(prefix.last().copied().unwrap_or(0.0) + v / total);
    }
    let values: Vec<f64> = values.iter().map(|v| v / total).collect();
    move |x| {
        if x <= min {
            return 0.0;
        }
        if x >= max {
            return 1.0;
        }
        let t = (x - min) / (max - min) * n as f64;
        let i = (t as usize).min(n - 1);
        prefix[i] + values[i] * (t - i as f64)
    }
}

pub fn piecewise_constant_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let values = [1.0, 3.0, 0.0, 2.0, 0.5];
    let (mut c, b) = case::<F>(
        "piecewise-constant",
        &[("values", "1,3,0,2,0.5"), ("min", "-1"), ("max", "3")],
    );
    c.checks.push((own_cdf(&b), s.ks));
    let r = piecewise_constant_cdf(&values, -1.0, 3.0);
    c.checks.push((
        Check::Ks {
            label: "independent cdf".into(),
            cdf: Arc::new(move |x: F| r(x.into_f64())),
        },
        s.ks,
    ));
    vec![c]
}

pub fn piecewise_linear<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("piecewise-linear");
    Ok(continuous(
        PiecewiseLinear1D::new(
            &list::<F>(p, "values")?,
            scalar_or(p, "min", F::ZERO)?,
            scalar_or(p, "max", F::ONE)?,
        )
        .map_err(|x| e(&x))?,
    ))
}

/// The independent CDF of a piecewise-linear density through `values` at equally spaced nodes.
fn piecewise_linear_cdf(
    values: &[f64],
    min: f64,
    max: f64,
) -> impl Fn(f64) -> f64 + Send + Sync + 'static {
    let segments = values.len() - 1;
    let areas: Vec<f64> = values.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
    let total: f64 = areas.iter().sum();
    let mut prefix = vec![0.0];
    for a in &areas {
        prefix.push(prefix.last().copied().unwrap_or(0.0) + a / total);
    }
    let values = values.to_vec();
    move |x| {
        if x <= min {
            return 0.0;
        }
        if x >= max {
            return 1.0;
        }
        let t = (x - min) / (max - min) * segments as f64;
        let i = (t as usize).min(segments - 1);
        let s = t - i as f64;
        let (a, b) = (values[i], values[i + 1]);
        prefix[i] + (a * s + 0.5 * (b - a) * s * s) / total
    }
}

pub fn piecewise_linear_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let values = [0.0, 2.0, 1.0, 3.0];
    let (mut c, b) = case::<F>("piecewise-linear", &[("values", "0,2,1,3")]);
    c.checks.push((own_cdf(&b), s.ks));
    let r = piecewise_linear_cdf(&values, 0.0, 1.0);
    c.checks.push((
        Check::Ks {
            label: "independent cdf".into(),
            cdf: Arc::new(move |x: F| r(x.into_f64())),
        },
        s.ks,
    ));
    vec![c]
}

pub fn alias<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("alias");
    let table = AliasTable::new(&list::<F>(p, "weights")?).map_err(|x| e(&x))?;
    let pmf = (0..DiscreteSampler::len(&table))
        .map(|i| DiscreteSampler::pmf(&table, i).into_f64())
        .collect();
    Ok(Built {
        sampler: DynSampler::index(table),
        cdf: None,
        pmf: Some(pmf),
        points: None,
        continuous: None,
        sweeper: None,
    })
}

pub fn alias_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    // χ² over the indices, against the weights and against the sampler's own pmf.
    let weights = [1.0, 2.0, 0.0, 3.0, 4.0, 0.25, 7.0];
    let (mut c, b) = case::<F>("alias", &[("weights", "1,2,0,3,4,0.25,7")]);
    let total: f64 = weights.iter().sum();
    c.checks.push((
        Check::Indices {
            label: "weights".into(),
            probabilities: weights.iter().map(|w| w / total).collect(),
        },
        s.chi2,
    ));
    c.checks.push((
        Check::Indices {
            label: "own pmf".into(),
            probabilities: b.pmf.clone().unwrap_or_default(),
        },
        s.chi2,
    ));
    c.second_level.push((0, s.seeds, s.per_seed));
    vec![c]
}

pub fn piecewise_constant_2d<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let e = error("piecewise-constant-2d");
    Ok(Built::of(DynSampler::planar(
        PiecewiseConstant2D::new(
            &list::<F>(p, "values")?,
            count(p, "width")?,
            count(p, "height")?,
            [F::ZERO; 2],
            [F::ONE; 2],
        )
        .map_err(|x| e(&x))?,
    )))
}

pub fn piecewise_constant_2d_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    // On [0,1]²: the grid is aligned with the table's cells.
    let (mut c, _) = case::<F>(
        "piecewise-constant-2d",
        &[
            ("values", "1,2,0,4,3,1,0.5,2,5,1,1,2"),
            ("width", "4"),
            ("height", "3"),
        ],
    );
    c.checks.push((
        Check::Grid(Domain::rectangle((0.0, 1.0), (0.0, 1.0), 16, 12)),
        s.chi2,
    ));
    vec![c]
}

// --- the continuous 1D samplers' generic checks and sweep subjects ---------------------------

/// The exponential's generic checks and sweep.
pub const EXPONENTIAL_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("rate", "1")],
        &[("rate", "2")],
        &[("rate", "1e-3")],
        &[("rate", "37.5")],
        &[("rate", "1e30")],
    ],
    swept: || {
        vec![
            Swept::new(
                "Exponential(1)",
                &[("rate", "1")],
                false,
                references::exponential,
            ),
            // The f32 sampler evaluates −ln_1p(−u)·(1/λ) in f64 and rounds once, so a rate whose
            // division rounds is held to the same 1 ulp.
            Swept::new(
                "Exponential(3.7) (sampled)",
                &[("rate", "3.7")],
                true,
                references::exponential,
            ),
        ]
    },
    ulp_limit: 1,
};

/// The power law's generic checks and sweep: the exact forms (½, 1, 2), the general one on both
/// sides of 1, and the extremes of the accepted range.
pub const POWER_LAW_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("exponent", "0.5")],
        &[("exponent", "1")],
        &[("exponent", "2")],
        &[("exponent", "0.2")],
        &[("exponent", "0.7")],
        &[("exponent", "3.7")],
        &[("exponent", "1e3")],
        // Not the largest accepted, 2²³: there f32 holds the density on about 250 floats below
        // 1, and the midpoint rule of the integral checks errs by 1% on that grid.
        &[("exponent", "1e5")],
    ],
    swept: || {
        vec![
            Swept::new(
                "PowerLaw(0.5)",
                &[("exponent", "0.5")],
                false,
                references::power_law,
            ),
            // The general form, ln u / a and exp in f64, rounded once.
            Swept::new(
                "PowerLaw(3.7) (sampled)",
                &[("exponent", "3.7")],
                true,
                references::power_law,
            ),
            Swept::new(
                "PowerLaw(0.2) (sampled)",
                &[("exponent", "0.2")],
                true,
                references::power_law,
            ),
        ]
    },
    ulp_limit: 1,
};

/// The truncated exponential's generic checks and sweep.
pub const TRUNCATED_EXPONENTIAL_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("rate", "1"), ("max", "2")],
        &[("rate", "0"), ("max", "3")],
        &[("rate", "1e-12"), ("max", "5")],
        &[("rate", "1e-9"), ("max", "1")],
        &[("rate", "50"), ("max", "1")],
    ],
    swept: || {
        vec![Swept::new(
            "TruncatedExponential(1.5, 2)",
            &[("rate", "1.5"), ("max", "2")],
            false,
            references::truncated_exponential,
        )]
    },
    ulp_limit: 1,
};

/// The linear density's generic checks and sweep (the decreasing ramp always sampled).
pub const LINEAR_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("a", "1"), ("b", "1")],
        &[("a", "0"), ("b", "1")],
        &[("a", "1"), ("b", "0")],
        &[("a", "0.3"), ("b", "5")],
        &[("a", "1e-30"), ("b", "1")],
    ],
    swept: || {
        vec![
            Swept::new(
                "Linear(0.3, 5)",
                &[("a", "0.3"), ("b", "5")],
                false,
                references::linear,
            ),
            Swept::new(
                "Linear(5, 0.3) (sampled)",
                &[("a", "5"), ("b", "0.3")],
                true,
                references::linear,
            ),
        ]
    },
    ulp_limit: 1,
};

/// The tent's generic checks and sweep.
pub const TENT_1D: Continuous1D = Continuous1D {
    round_trip_bound: 2.0,
    checked: &[
        &[("radius", "1")],
        &[("radius", "1e-3")],
        &[("radius", "1e4")],
    ],
    swept: || {
        vec![Swept::new(
            "Tent(1.5)",
            &[("radius", "1.5")],
            false,
            references::tent,
        )]
    },
    ulp_limit: 1,
};

/// The piecewise-constant table's generic checks and sweep.
pub const PIECEWISE_CONSTANT_1D: Continuous1D = Continuous1D {
    round_trip_bound: 4.0,
    checked: &[
        &[("values", "1,2,3"), ("min", "0"), ("max", "1")],
        &[("values", "0,0,1,0,2,0,0"), ("min", "-1"), ("max", "2")],
        &[("values", "1,0,2"), ("min", "-1"), ("max", "2")],
        &[("values", "5"), ("min", "0"), ("max", "1e-3")],
        &[("values", "1e-20,1,1e10,0,7"), ("min", "10"), ("max", "20")],
    ],
    swept: || {
        // 64 bins with zeros, a tiny bin and a dominant one, on [1, 9].
        let values: Vec<String> = (0..64)
            .map(|i| match i % 8 {
                0 | 5 => 0.0f32,
                3 => 1e-6,
                _ => 1.0 + (i as f32 * 0.37).sin().abs() * 10.0,
            })
            .map(|v| format!("{v:?}"))
            .collect();
        vec![Swept::new(
            "PiecewiseConstant1D(64 bins, zeros, on [1, 9])",
            &[("values", &values.join(",")), ("min", "1"), ("max", "9")],
            false,
            references::piecewise_constant,
        )]
    },
    ulp_limit: 1,
};

/// The piecewise-linear table's generic checks and sweep.
pub const PIECEWISE_LINEAR_1D: Continuous1D = Continuous1D {
    round_trip_bound: 4.0,
    checked: &[
        &[("values", "0,1,0"), ("min", "0"), ("max", "2")],
        &[("values", "1,1"), ("min", "-3"), ("max", "-1")],
        &[("values", "0,0,1,3,0,0"), ("min", "0"), ("max", "5")],
        &[("values", "2,1e-5,3,3,0"), ("min", "0"), ("max", "1")],
        &[("values", "0,1,0,3"), ("min", "0"), ("max", "3")],
    ],
    swept: || {
        vec![
            Swept::new(
                "PiecewiseLinear1D([0,0,1,3,0.5,0,2,2,1e-5,4,0] on [1, 9])",
                &[
                    ("values", "0,0,1,3,0.5,0,2,2,1e-5,4,0"),
                    ("min", "1"),
                    ("max", "9"),
                ],
                false,
                references::piecewise_linear,
            ),
            // The table on which fuzz/piecewise_linear_1d found f64 stepping back by 16 ulps (the
            // cancellation in min + (i + t)·h with min = −119, max = 0): f32 must stay monotone.
            Swept::new(
                "PiecewiseLinear1D([0.53125,0,0,0,1216,0,8704] on [−119, 0])",
                &[
                    ("values", "0.53125,0,0,0,1216,0,8704"),
                    ("min", "-119"),
                    ("max", "0"),
                ],
                false,
                references::piecewise_linear,
            ),
        ]
    },
    ulp_limit: 1,
};

/// The 2D table's [`Warp2D`]: a stress subject only (the generic checks are the direction and
/// disk warps'; the table's own tests are mc-inversion's).
pub const PIECEWISE_CONSTANT_2D_2D: Warp2D = warp_2d!(no_checked, piecewise_constant_2d_stressed);

/// An 8 × 6 environment map with zero cells and rows over [0, 2] × [−1, 1], measured only.
fn piecewise_constant_2d_stressed() -> Vec<Stressed> {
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
    vec![Stressed {
        name: "PiecewiseConstant2D(8×6, zero cells and row, on [0,2]×[−1,1])".into(),
        eval: planar(map32, map64, |p| {
            (0.0..=2.0).contains(&p.x) && (-1.0..=1.0).contains(&p.y)
        }),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: everywhere,
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    }]
}
