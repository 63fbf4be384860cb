//! The validation suite: every sampler of the workspace with its tests, the mutants that must be
//! rejected, and (behind `--include-broken`) a deliberately broken sampler.

use crate::registry::{CliFloat, Params, build};
use mc_core::{Sampler, Vector3};
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};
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

/// Parameters from `(name, value)` pairs.
pub fn params(pairs: &[(&str, &str)]) -> Params {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// `name=value name=value`, or `-` for none.
pub fn describe(pairs: &[(&str, &str)]) -> String {
    if pairs.is_empty() {
        return "-".into();
    }
    pairs
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// A case of catalogue entry `name` with parameters `pairs`, and what was built.
pub fn case<F: CliFloat>(
    name: &str,
    pairs: &[(&str, &str)],
) -> (Case<F>, crate::registry::Built<F>) {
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

/// KS against the sampler's own cdf.
pub fn own_cdf<F: CliFloat>(built: &crate::registry::Built<F>) -> Check<F> {
    let cdf = built.cdf.clone().unwrap_or_else(|| Arc::new(|_| f64::NAN));
    Check::Ks {
        label: "own cdf".into(),
        cdf,
    }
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
