//! Building a catalogue entry from command-line parameters: the parameter parsers, the built
//! sampler with what validation needs of it, and [`build`]. The entries themselves are in
//! [`crate::catalogue`].

use crate::catalogue::{Builder, Cases, Entry};
use crate::stress::sweep::Sweeper;
use mc_core::Float;
use mc_inversion::ContinuousSampler;
use mc_validate::erased::DynSampler;
use std::collections::BTreeMap;
use std::fmt::{Debug, Display};
use std::str::FromStr;
use std::sync::Arc;

/// f32 or f64, with exact parsing and shortest round-trip printing, picking its builder and
/// validation cases out of a catalogue entry.
pub trait CliFloat: Float + FromStr + Display + Debug + Send + Sync + 'static {
    /// The entry's builder in this precision.
    fn builder(entry: &Entry) -> Builder<Self>;
    /// The entry's validation cases in this precision.
    fn cases(entry: &Entry) -> Cases<Self>;
    /// The stress sweep of a 1D sampler, compiled for its type: f32 only.
    fn sweeper<S: ContinuousSampler<Self> + Send + Sync + Clone + 'static>(
        sampler: &S,
    ) -> Option<Sweeper>;
}

impl CliFloat for f32 {
    fn builder(entry: &Entry) -> Builder<f32> {
        entry.build_f32
    }
    fn cases(entry: &Entry) -> Cases<f32> {
        entry.cases_f32
    }
    fn sweeper<S: ContinuousSampler<f32> + Send + Sync + Clone + 'static>(
        sampler: &S,
    ) -> Option<Sweeper> {
        Some(crate::stress::sweep::sweeper(sampler.clone()))
    }
}

impl CliFloat for f64 {
    fn builder(entry: &Entry) -> Builder<f64> {
        entry.build_f64
    }
    fn cases(entry: &Entry) -> Cases<f64> {
        entry.cases_f64
    }
    fn sweeper<S>(_: &S) -> Option<Sweeper> {
        None
    }
}

/// A parameter of a sampler on the command line.
pub struct Param {
    /// Its name, without the dashes.
    pub name: &'static str,
    /// What `--list` shows for it (after the name).
    pub shape: &'static str,
    /// Whether it may be left out.
    pub optional: bool,
}

/// A point set's point `index`, or the reason it has none.
pub type PointsFn<F> = Arc<dyn Fn(u64) -> Result<Vec<F>, String> + Send + Sync>;

/// The `--list` line of an entry: `name --p1 --p2 [--opt1 --opt2]`.
pub fn list_line(entry: &Entry) -> String {
    let mut s = entry.name.to_string();
    let optional: Vec<String> = entry
        .params
        .iter()
        .filter(|p| p.optional)
        .map(|p| format!("--{}{}", p.name, p.shape))
        .collect();
    for p in entry.params.iter().filter(|p| !p.optional) {
        s.push_str(&format!(" --{}{}", p.name, p.shape));
    }
    if !optional.is_empty() {
        s.push_str(&format!(" [{}]", optional.join(" ")));
    }
    s
}

/// A built sampler, with what the validation suite needs to test it.
pub struct Built<F> {
    /// The sampler.
    pub sampler: DynSampler<F>,
    /// Its own CDF, for 1D samplers.
    pub cdf: Option<Arc<dyn Fn(F) -> f64 + Send + Sync>>,
    /// Its pmf over `0..len`, for discrete samplers.
    pub pmf: Option<Vec<f64>>,
    /// For QMC point sets (which take no uniforms): point `index`, seeded by `--seed`.
    pub points: Option<PointsFn<F>>,
    /// For 1D samplers: the typed sampler itself, for the checks and sweeps that need its
    /// support, cdf and inverse (the crate-level checks of `catalogue`'s tests, `stress`).
    pub continuous: Option<SharedContinuous<F>>,
    /// For 1D f32 samplers: the stress sweep, compiled for the sampler's type.
    pub sweeper: Option<Sweeper>,
}

/// A typed 1D sampler shared between threads.
pub type SharedContinuous<F> = Arc<dyn ContinuousSampler<F> + Send + Sync>;

impl<F> Built<F> {
    /// A sampler with nothing else (no cdf, pmf or points).
    pub fn of(sampler: DynSampler<F>) -> Self {
        Built {
            sampler,
            cdf: None,
            pmf: None,
            points: None,
            continuous: None,
            sweeper: None,
        }
    }
}

/// Parameter values by name, as given on the command line.
pub type Params = BTreeMap<String, String>;

pub fn scalar<F: CliFloat>(params: &Params, name: &str) -> Result<F, String> {
    let raw = params
        .get(name)
        .ok_or_else(|| format!("missing parameter --{name}"))?;
    raw.trim()
        .parse::<F>()
        .map_err(|_| format!("--{name}: `{raw}` is not a number"))
}

pub fn scalar_or<F: CliFloat>(params: &Params, name: &str, default: F) -> Result<F, String> {
    if params.contains_key(name) {
        scalar(params, name)
    } else {
        Ok(default)
    }
}

pub fn list<F: CliFloat>(params: &Params, name: &str) -> Result<Vec<F>, String> {
    let raw = params
        .get(name)
        .ok_or_else(|| format!("missing parameter --{name}"))?;
    raw.split(',')
        .enumerate()
        .map(|(i, v)| {
            v.trim()
                .parse::<F>()
                .map_err(|_| format!("--{name}: entry {i} `{v}` is not a number"))
        })
        .collect()
}

/// A positive integer parameter.
pub fn count(params: &Params, name: &str) -> Result<usize, String> {
    let raw = params
        .get(name)
        .ok_or_else(|| format!("missing parameter --{name}"))?;
    match raw.trim().parse::<usize>() {
        Ok(v) if v > 0 => Ok(v),
        _ => Err(format!("--{name}: `{raw}` is not a positive integer")),
    }
}

/// A 1D sampler with its own cdf.
pub fn continuous<F: CliFloat, S: ContinuousSampler<F> + Send + Sync + Clone + 'static>(
    s: S,
) -> Built<F> {
    let c = s.clone();
    Built {
        sampler: DynSampler::scalar(s.clone()),
        cdf: Some(Arc::new(move |x| c.cdf(x).into_f64())),
        pmf: None,
        points: None,
        sweeper: F::sweeper(&s),
        continuous: Some(Arc::new(s)),
    }
}

/// Builds sampler `name` in precision `F` from `params`, checking that every parameter given is
/// one the sampler takes.
pub fn build<F: CliFloat>(name: &str, params: &Params) -> Result<Built<F>, String> {
    build_seeded(name, params, 0)
}

/// [`build`], with the seed of the randomized QMC point sets.
pub fn build_seeded<F: CliFloat>(
    name: &str,
    params: &Params,
    seed: u64,
) -> Result<Built<F>, String> {
    let entry = crate::catalogue::find(name)?;
    for key in params.keys() {
        if !entry.params.iter().any(|p| p.name == key) {
            let takes: Vec<String> = entry
                .params
                .iter()
                .map(|p| format!("--{}", p.name))
                .collect();
            let hint = crate::cli::closest(key, entry.params.iter().map(|p| p.name))
                .map(|c| format!(": did you mean `--{c}`?"))
                .unwrap_or_default();
            return Err(format!(
                "sampler `{name}` takes no parameter --{key}{hint} (it takes: {})",
                if takes.is_empty() {
                    "none".to_string()
                } else {
                    takes.join(", ")
                }
            ));
        }
    }
    F::builder(entry)(params, seed)
}

/// The Levenshtein distance between two names, for "did you mean".
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}
