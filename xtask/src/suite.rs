//! The validation suite: every sampler of the workspace with its tests, the mutants that must be
//! rejected, and (behind `--include-broken`) a deliberately broken sampler.

use crate::registry::{CliFloat, Params, build, build_seeded};
use mc_core::{Sampler, Vector3};
use mc_inversion::ContinuousSampler;
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};
use statrs::distribution::ContinuousCDF;
use std::sync::Arc;

/// Sample counts of one run.
#[derive(Clone, Copy, Debug)]
pub struct Sizes {
    /// Samples of a 1D KS test.
    pub ks: usize,
    /// Samples of a χ² test.
    pub chi2: usize,
    /// Samples of the 1.01 cosine mutant (it needs power).
    pub mutant_chi2: usize,
    /// Seeds of a second-level test.
    pub seeds: usize,
    /// Samples per seed of a second-level test.
    pub per_seed: usize,
    /// Seeds of a randomized-QMC uniformity test.
    pub qmc_seeds: usize,
}

impl Sizes {
    /// `--quick` or the full run; `--samples N` overrides `ks` and `chi2`.
    pub fn new(quick: bool, samples: Option<usize>) -> Self {
        let mut s = if quick {
            Sizes {
                ks: 200_000,
                chi2: 1_000_000,
                mutant_chi2: 4_000_000,
                seeds: 100,
                per_seed: 10_000,
                qmc_seeds: 20_000,
            }
        } else {
            Sizes {
                ks: 2_000_000,
                chi2: 10_000_000,
                mutant_chi2: 10_000_000,
                seeds: 500,
                per_seed: 50_000,
                qmc_seeds: 200_000,
            }
        };
        if let Some(n) = samples {
            s.ks = n;
            s.chi2 = n;
        }
        s
    }
}

/// A randomized point set's validation row: its name, parameters, dimension count, and the
/// number of points when the index must be drawn at random.
type PointSetRow = (
    &'static str,
    &'static [(&'static str, &'static str)],
    usize,
    Option<u64>,
);

fn params(pairs: &[(&str, &str)]) -> Params {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn describe(pairs: &[(&str, &str)]) -> String {
    if pairs.is_empty() {
        return "-".into();
    }
    pairs
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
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

fn case<F: CliFloat>(name: &str, pairs: &[(&str, &str)]) -> (Case<F>, crate::registry::Built<F>) {
    let built = build::<F>(name, &params(pairs))
        .unwrap_or_else(|e| unreachable!("the suite's own parameters are valid: {e}"));
    let sampler = build::<F>(name, &params(pairs))
        .map(|b| b.sampler)
        .unwrap_or_else(|e| unreachable!("{e}"));
    (
        Case {
            name: name.into(),
            params: describe(pairs),
            sampler,
            checks: Vec::new(),
            second_level: Vec::new(),
            mutant: false,
        },
        built,
    )
}

fn own_cdf<F: CliFloat>(built: &crate::registry::Built<F>) -> Check<F> {
    let cdf = built.cdf.clone().unwrap_or_else(|| Arc::new(|_| f64::NAN));
    Check::Ks {
        label: "own cdf".into(),
        cdf,
    }
}

/// The real samplers, in precision `F`.
pub fn samplers<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let mut out = Vec::new();
    // 1D: KS against the sampler's own CDF, and against an independent reference where one exists.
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
    out.push(c);

    let (mut c, b) = case::<F>("exponential", &[("rate", "1e-3")]);
    c.checks.push((own_cdf(&b), s.ks));
    out.push(c);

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
    out.push(c);

    for pairs in [[("a", "1"), ("b", "3")], [("a", "0"), ("b", "1")]] {
        let (mut c, b) = case::<F>("linear", &pairs);
        c.checks.push((own_cdf(&b), s.ks));
        out.push(c);
    }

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
    out.push(c);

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
    out.push(c);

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
    out.push(c);

    // Discrete: χ² over the indices, against the weights and against the sampler's own pmf.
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
    out.push(c);

    // 2D table on [0,1]²: the grid is aligned with the table's cells.
    let (mut c, _) = case::<F>(
        "piecewise-constant-2d",
        &[
            ("values", "1,2,0,4,3,1,0.5,2,5,1,1,2"),
            ("width", "4"),
            ("height", "3"),
        ],
    );
    c.checks.push((
        Check::Grid(Domain::Rect {
            x: (0.0, 1.0),
            y: (0.0, 1.0),
            nx: 16,
            ny: 12,
        }),
        s.chi2,
    ));
    out.push(c);

    // Directions and disks: χ² on equal-area grids.
    for (name, layout) in [
        ("uniform-hemisphere", Domain::hemisphere(16, 32)),
        ("cosine-hemisphere", Domain::hemisphere(16, 32)),
        ("uniform-sphere", Domain::sphere(32, 32)),
    ] {
        let (mut c, _) = case::<F>(name, &[]);
        c.checks.push((Check::Grid(layout), s.chi2));
        if name == "cosine-hemisphere" {
            c.second_level.push((0, s.seeds / 2, s.per_seed * 5));
        }
        out.push(c);
    }
    for (cos_max, bands) in [("0.8", 16), ("0.99999", 8), ("-0.5", 24)] {
        // The grid's edge is the cap's edge as F rounds it, so that no jump falls inside a cell.
        let cm: f64 = cos_max.parse::<F>().map(|c| c.into_f64()).unwrap_or(0.0);
        let (mut c, _) = case::<F>("cone", &[("cos-max", cos_max)]);
        c.checks
            .push((Check::Grid(Domain::cone(cm, bands, 32)), s.chi2));
        out.push(c);
    }
    for exponent in ["1", "5", "200"] {
        let (mut c, _) = case::<F>("cosine-power", &[("exponent", exponent)]);
        // Sharp lobes put their mass near the pole: band edges in 1 − z on a geometric scale.
        let layout = if exponent == "200" {
            let mut z_edges = vec![-1.0, 0.0];
            let mut edges: Vec<f64> = (0..=14).map(|i| 1.0 - 0.2 * 0.6f64.powi(i)).collect();
            edges.push(1.0);
            z_edges.extend(edges.into_iter().filter(|&z| z > 0.0));
            Domain::Sphere {
                z_edges,
                phi_bins: 16,
            }
        } else {
            Domain::hemisphere(16, 32)
        };
        c.checks.push((Check::Grid(layout), s.chi2));
        out.push(c);
    }
    // Randomized QMC: over many seeds, one point of a scrambled sequence is uniform.
    // Each "sample" is a fresh seed (72 random bits from three uniforms); the row tests
    // coordinate 3 of point 5 by KS, and coordinates (0, 1) of point 3 by χ² on [0,1]².
    // (name, parameters, dimensions, points): sets whose point i sits in stratum i (stratified,
    // Latin hypercube) draw the index at random from the seed too, which makes it uniform.
    let point_sets: [PointSetRow; 9] = [
        ("sobol", &[("dims", "4"), ("scramble", "xor")], 4, None),
        ("sobol", &[("dims", "4"), ("scramble", "owen")], 4, None),
        ("halton", &[("dims", "4"), ("scramble", "permute")], 4, None),
        ("halton", &[("dims", "4"), ("scramble", "owen")], 4, None),
        ("owen-sobol", &[("dims", "4")], 4, None),
        ("kronecker", &[("dims", "4")], 4, None),
        ("stratified", &[("strata", "8"), ("dims", "2")], 2, Some(64)),
        (
            "latin-hypercube",
            &[("points", "16"), ("dims", "4")],
            4,
            Some(16),
        ),
        ("independent", &[("dims", "4")], 4, None),
    ];
    for (name, pairs, dimensions, points) in point_sets {
        for two_d in [false, true] {
            let p = params(pairs);
            let scramble = describe(pairs);
            let last = (dimensions - 1).min(3);
            let (index, dims) = if two_d {
                (3u64, [0usize, 1])
            } else {
                (5u64, [last, last])
            };
            let name_owned = name.to_string();
            let sampler = DynSampler::new(
                3,
                move |u: &[F]| {
                    let seed = u.iter().fold(0u64, |acc, &v| {
                        (acc << 24) ^ (v.into_f64() * 16_777_216.0) as u64
                    });
                    let index = points.map_or(index, |n| mc_rng::mix64(seed) % n);
                    let point = build_seeded::<F>(&name_owned, &p, seed)
                        .ok()
                        .and_then(|b| b.points)
                        .and_then(|f| f(index).ok());
                    match point {
                        Some(v) if two_d => Point::Planar(v[dims[0]], v[dims[1]]),
                        Some(v) => Point::Scalar(v[dims[0]]),
                        None => Point::Scalar(F::nan()),
                    }
                },
                |x| match x {
                    Point::Planar(a, b)
                        if (F::ZERO..F::ONE).contains(&a) && (F::ZERO..F::ONE).contains(&b) =>
                    {
                        F::ONE
                    }
                    _ => F::ZERO,
                },
            );
            let check = if two_d {
                Check::Grid(Domain::Rect {
                    x: (0.0, 1.0),
                    y: (0.0, 1.0),
                    nx: 8,
                    ny: 8,
                })
            } else {
                Check::Ks {
                    label: "uniform over seeds".into(),
                    cdf: Arc::new(|x: F| x.into_f64().clamp(0.0, 1.0)),
                }
            };
            out.push(Case {
                name: name.into(),
                params: format!(
                    "{scramble} point {} dim {}",
                    if points.is_some() {
                        "random".to_string()
                    } else {
                        index.to_string()
                    },
                    if two_d {
                        "0,1".to_string()
                    } else {
                        last.to_string()
                    }
                ),
                sampler,
                checks: vec![(check, s.qmc_seeds)],
                second_level: Vec::new(),
                mutant: false,
            });
        }
    }
    for name in ["concentric-disk", "polar-disk"] {
        let (mut c, _) = case::<F>(name, &[]);
        c.checks.push((
            Check::Grid(Domain::Disk {
                r2_bins: 16,
                phi_bins: 32,
            }),
            s.chi2,
        ));
        out.push(c);
    }
    out
}

/// The mutants, each a real sampler made wrong in one documented way; every one must be rejected.
pub fn mutants<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let mut out = Vec::new();
    let mutant =
        |name: &str, params: &str, sampler: DynSampler<F>, check: Check<F>, n: usize| Case {
            name: name.into(),
            params: params.into(),
            sampler,
            checks: vec![(check, n)],
            second_level: Vec::new(),
            mutant: true,
        };

    // 1. A pdf scaled by 1.01: the exponential whose claimed CDF is 1.01·F.
    let e = mc_inversion::Exponential::new(F::TWO).unwrap_or_else(|x| unreachable!("{x}"));
    out.push(mutant(
        "mutant: exponential pdf×1.01",
        "rate=2",
        DynSampler::scalar(e),
        Check::Ks {
            label: "own cdf".into(),
            cdf: Arc::new(move |x: F| 1.01 * e.cdf(x).into_f64()),
        },
        s.ks,
    ));

    // 2. A mirrored exponential: draws max − x from the truncated exponential on [0, max].
    let t = mc_inversion::TruncatedExponential::new(F::from_f64(1.5), F::TWO)
        .unwrap_or_else(|x| unreachable!("{x}"));
    let m = t;
    out.push(mutant(
        "mutant: mirrored exponential",
        "rate=1.5 max=2",
        DynSampler::new(
            1,
            move |u| Point::Scalar(F::TWO - m.sample(u[0])),
            move |_| F::ZERO,
        ),
        Check::Ks {
            label: "own cdf".into(),
            cdf: Arc::new(move |x: F| t.cdf(x).into_f64()),
        },
        s.ks,
    ));

    // 3. A cosine hemisphere claiming cos θ/(1.01π).
    out.push(mutant(
        "mutant: cosine-hemisphere pdf/1.01",
        "-",
        DynSampler::new(
            2,
            |u| {
                let d = Sampler::<F>::sample(&mc_hemisphere::CosineHemisphere, [u[0], u[1]]);
                Point::Direction(d.x(), d.y(), d.z())
            },
            |x| match x {
                Point::Direction(_, _, z) if z >= F::ZERO => z * F::INV_PI / F::from_f64(1.01),
                _ => F::ZERO,
            },
        ),
        Check::Grid(Domain::hemisphere(8, 8)),
        s.mutant_chi2,
    ));

    // 4. A table whose weights are off by one bin: built from the weights rotated by one.
    let weights = [1.0, 2.0, 0.0, 3.0, 4.0, 0.25, 7.0];
    let total: f64 = weights.iter().sum();
    let mut rotated: Vec<F> = weights.iter().map(|&w| F::from_f64(w)).collect();
    rotated.rotate_left(1);
    let table = mc_inversion::AliasTable::new(&rotated).unwrap_or_else(|x| unreachable!("{x}"));
    out.push(mutant(
        "mutant: alias off by one bin",
        "weights=1,2,0,3,4,0.25,7",
        DynSampler::index(table),
        Check::Indices {
            label: "weights".into(),
            probabilities: weights.iter().map(|w| w / total).collect(),
        },
        s.chi2 / 10,
    ));
    out
}

/// A deliberately broken sampler (not a mutant: its failure fails the run): draws the uniform
/// hemisphere but claims the cosine pdf.
pub fn broken<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    vec![Case {
        name: "broken-cosine-hemisphere".into(),
        params: "-".into(),
        sampler: DynSampler::new(
            2,
            |u| {
                let d = Sampler::<F>::sample(&mc_hemisphere::UniformHemisphere, [u[0], u[1]]);
                Point::Direction(d.x(), d.y(), d.z())
            },
            |x| match x {
                Point::Direction(_, _, z) if z >= F::ZERO => z * F::INV_PI,
                _ => F::ZERO,
            },
        ),
        checks: vec![(Check::Grid(Domain::hemisphere(8, 16)), s.chi2 / 10)],
        second_level: Vec::new(),
        mutant: false,
    }]
}
