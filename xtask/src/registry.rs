//! Every sampler of the workspace by its command-line name, with its parameters: what
//! `cargo xtask sample` exposes and what the validation suite builds its cases from.

use mc_core::{Float, Sampler};
use mc_inversion::{
    AliasTable, ContinuousSampler, Exponential, Linear, PiecewiseConstant1D, PiecewiseConstant2D,
    PiecewiseLinear1D, Tent, TruncatedExponential,
};
use mc_validate::erased::{DynSampler, Point};
use std::collections::BTreeMap;
use std::fmt::{Debug, Display};
use std::str::FromStr;
use std::sync::Arc;

/// f32 or f64, with exact parsing and shortest round-trip printing.
pub trait CliFloat: Float + FromStr + Display + Debug + Send + Sync + 'static {}
impl CliFloat for f32 {}
impl CliFloat for f64 {}

/// A parameter of a sampler on the command line.
pub struct Param {
    /// Its name, without the dashes.
    pub name: &'static str,
    /// What `--list` shows for it (after the name).
    pub shape: &'static str,
    /// Whether it may be left out.
    pub optional: bool,
}

/// One sampler's entry.
pub struct Entry {
    /// The name.
    pub name: &'static str,
    /// Its parameters.
    pub params: &'static [Param],
}

const fn p(name: &'static str, shape: &'static str, optional: bool) -> Param {
    Param {
        name,
        shape,
        optional,
    }
}

/// Every sampler `sample` knows, in `--list` order.
pub const ENTRIES: &[Entry] = &[
    Entry {
        name: "exponential",
        params: &[p("rate", "", false)],
    },
    Entry {
        name: "truncated-exponential",
        params: &[p("rate", "", false), p("max", "", false)],
    },
    Entry {
        name: "linear",
        params: &[p("a", "", false), p("b", "", false)],
    },
    Entry {
        name: "tent",
        params: &[p("radius", "", false)],
    },
    Entry {
        name: "piecewise-constant",
        params: &[
            p("values", " v1,v2,...", false),
            p("min", "", true),
            p("max", "", true),
        ],
    },
    Entry {
        name: "piecewise-linear",
        params: &[
            p("values", " v1,v2,...", false),
            p("min", "", true),
            p("max", "", true),
        ],
    },
    Entry {
        name: "alias",
        params: &[p("weights", " w1,w2,...", false)],
    },
    Entry {
        name: "piecewise-constant-2d",
        params: &[
            p("values", " ...", false),
            p("width", " W", false),
            p("height", " H", false),
        ],
    },
    Entry {
        name: "uniform-hemisphere",
        params: &[],
    },
    Entry {
        name: "cosine-hemisphere",
        params: &[],
    },
    Entry {
        name: "uniform-sphere",
        params: &[],
    },
    Entry {
        name: "cone",
        params: &[p("cos-max", " C", false)],
    },
    Entry {
        name: "cosine-power",
        params: &[p("exponent", " N", false)],
    },
    Entry {
        name: "concentric-disk",
        params: &[],
    },
    Entry {
        name: "polar-disk",
        params: &[],
    },
    Entry {
        name: "uniform",
        params: &[p("dims", " D", false)],
    },
    Entry {
        name: "sobol",
        params: &[
            p("dims", " D", false),
            p("scramble", " none|xor|owen", true),
        ],
    },
    Entry {
        name: "halton",
        params: &[
            p("dims", " D", false),
            p("scramble", " none|permute|owen", true),
        ],
    },
    Entry {
        name: "owen-sobol",
        params: &[p("dims", " D", false)],
    },
    Entry {
        name: "kronecker",
        params: &[p("dims", " D", false)],
    },
    Entry {
        name: "stratified",
        params: &[p("strata", " N", false), p("dims", " 1|2", true)],
    },
    Entry {
        name: "latin-hypercube",
        params: &[p("points", " N", false), p("dims", " D", false)],
    },
    Entry {
        name: "independent",
        params: &[p("dims", " D", false)],
    },
];

/// A point set's point `index` in `dims` dimensions, or the reason it has none.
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
}

/// Parameter values by name, as given on the command line.
pub type Params = BTreeMap<String, String>;

fn scalar<F: CliFloat>(params: &Params, name: &str) -> Result<F, String> {
    let raw = params
        .get(name)
        .ok_or_else(|| format!("missing parameter --{name}"))?;
    raw.trim()
        .parse::<F>()
        .map_err(|_| format!("--{name}: `{raw}` is not a number"))
}

fn scalar_or<F: CliFloat>(params: &Params, name: &str, default: F) -> Result<F, String> {
    if params.contains_key(name) {
        scalar(params, name)
    } else {
        Ok(default)
    }
}

fn list<F: CliFloat>(params: &Params, name: &str) -> Result<Vec<F>, String> {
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

fn continuous<F: CliFloat, S: ContinuousSampler<F> + Send + Sync + Clone + 'static>(
    s: S,
) -> Built<F> {
    let c = s.clone();
    Built {
        sampler: DynSampler::scalar(s),
        cdf: Some(Arc::new(move |x| c.cdf(x).into_f64())),
        pmf: None,
        points: None,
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
    let entry = ENTRIES
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| format!("unknown sampler `{name}` (see `cargo xtask sample --list`)"))?;
    for key in params.keys() {
        if !entry.params.iter().any(|p| p.name == key) {
            return Err(format!("sampler `{name}` takes no parameter --{key}"));
        }
    }
    let e = |err: &dyn Display| format!("{name}: {err}");
    let none = |sampler| Built {
        sampler,
        cdf: None,
        pmf: None,
        points: None,
    };
    Ok(match name {
        "exponential" => {
            continuous(Exponential::new(scalar::<F>(params, "rate")?).map_err(|x| e(&x))?)
        }
        "truncated-exponential" => continuous(
            TruncatedExponential::new(scalar::<F>(params, "rate")?, scalar::<F>(params, "max")?)
                .map_err(|x| e(&x))?,
        ),
        "linear" => continuous(
            Linear::new(scalar::<F>(params, "a")?, scalar::<F>(params, "b")?).map_err(|x| e(&x))?,
        ),
        "tent" => continuous(Tent::new(scalar::<F>(params, "radius")?).map_err(|x| e(&x))?),
        "piecewise-constant" => continuous(
            PiecewiseConstant1D::new(
                &list::<F>(params, "values")?,
                scalar_or(params, "min", F::ZERO)?,
                scalar_or(params, "max", F::ONE)?,
            )
            .map_err(|x| e(&x))?,
        ),
        "piecewise-linear" => continuous(
            PiecewiseLinear1D::new(
                &list::<F>(params, "values")?,
                scalar_or(params, "min", F::ZERO)?,
                scalar_or(params, "max", F::ONE)?,
            )
            .map_err(|x| e(&x))?,
        ),
        "alias" => {
            let table = AliasTable::new(&list::<F>(params, "weights")?).map_err(|x| e(&x))?;
            let pmf = (0..mc_inversion::DiscreteSampler::len(&table))
                .map(|i| mc_inversion::DiscreteSampler::pmf(&table, i).into_f64())
                .collect();
            Built {
                sampler: DynSampler::index(table),
                cdf: None,
                pmf: Some(pmf),
                points: None,
            }
        }
        "piecewise-constant-2d" => none(DynSampler::planar(
            PiecewiseConstant2D::new(
                &list::<F>(params, "values")?,
                count(params, "width")?,
                count(params, "height")?,
                [F::ZERO; 2],
                [F::ONE; 2],
            )
            .map_err(|x| e(&x))?,
        )),
        "uniform-hemisphere" => none(DynSampler::direction(mc_hemisphere::UniformHemisphere)),
        "cosine-hemisphere" => none(DynSampler::direction(mc_hemisphere::CosineHemisphere)),
        "uniform-sphere" => none(DynSampler::direction(mc_hemisphere::UniformSphere)),
        "cone" => none(DynSampler::direction(
            mc_hemisphere::UniformCone::new(scalar::<F>(params, "cos-max")?).map_err(|x| e(&x))?,
        )),
        "cosine-power" => none(DynSampler::direction(
            mc_hemisphere::CosinePowerLobe::new(scalar::<F>(params, "exponent")?)
                .map_err(|x| e(&x))?,
        )),
        "concentric-disk" => none(DynSampler::planar(mc_hemisphere::ConcentricDisk)),
        "polar-disk" => none(DynSampler::planar(mc_hemisphere::PolarDisk)),
        "uniform" => {
            let dims = count(params, "dims")?;
            if dims > 1 << 16 {
                return Err(format!("--dims: {dims} is more than 65536"));
            }
            none(DynSampler::new(
                dims,
                |u: &[F]| Point::Many(u.to_vec()),
                move |x| match x {
                    Point::Many(v)
                        if v.len() == dims && v.iter().all(|c| *c >= F::ZERO && *c < F::ONE) =>
                    {
                        F::ONE
                    }
                    _ => F::ZERO,
                },
            ))
        }
        "sobol" | "halton" => {
            let dims = count(params, "dims")?;
            if dims > 1024 {
                return Err(format!(
                    "--dims: {dims} is more than the 1024 dimensions of {name}"
                ));
            }
            let scramble = params.get("scramble").map(String::as_str).unwrap_or("none");
            let points: PointsFn<F> = if name == "sobol" {
                let scramble = match scramble {
                    "none" => mc_qmc::SobolScramble::None,
                    "xor" => mc_qmc::SobolScramble::DigitalShift,
                    "owen" => mc_qmc::SobolScramble::Owen,
                    other => return Err(format!("--scramble: `{other}` is not none, xor or owen")),
                };
                let set = mc_qmc::Sobol::new(scramble, seed);
                Arc::new(move |i| point_of::<F, _>(&set, i, dims))
            } else {
                let scramble = match scramble {
                    "none" => mc_qmc::HaltonScramble::None,
                    "permute" => mc_qmc::HaltonScramble::DigitPermutation,
                    "owen" => mc_qmc::HaltonScramble::Owen,
                    other => {
                        return Err(format!(
                            "--scramble: `{other}` is not none, permute or owen"
                        ));
                    }
                };
                let set = mc_qmc::Halton::new(scramble, seed);
                Arc::new(move |i| point_of::<F, _>(&set, i, dims))
            };
            let sampler = DynSampler::new(
                0,
                |_| Point::Many(Vec::new()),
                move |x| match x {
                    Point::Many(v)
                        if v.len() == dims && v.iter().all(|c| *c >= F::ZERO && *c < F::ONE) =>
                    {
                        F::ONE
                    }
                    _ => F::ZERO,
                },
            );
            Built {
                sampler,
                cdf: None,
                pmf: None,
                points: Some(points),
            }
        }
        "owen-sobol" | "kronecker" | "stratified" | "latin-hypercube" | "independent" => {
            let to_u32 = |n: usize, what: &str| {
                u32::try_from(n).map_err(|_| format!("--{what}: {n} is more than 2³² − 1"))
            };
            let (dims, points): (usize, PointsFn<F>) = match name {
                "owen-sobol" => {
                    let dims = count(params, "dims")?;
                    let set = mc_qmc::OwenSobol::new(seed);
                    (dims, Arc::new(move |i| point_of::<F, _>(&set, i, dims)))
                }
                "kronecker" => {
                    let dims = count(params, "dims")?;
                    let set = mc_qmc::Kronecker::roberts(to_u32(dims, "dims")?, seed)
                        .map_err(|e| format!("--dims: {e}"))?;
                    (dims, Arc::new(move |i| point_of::<F, _>(&set, i, dims)))
                }
                "stratified" => {
                    let strata = to_u32(count(params, "strata")?, "strata")?;
                    let dims = if params.contains_key("dims") {
                        count(params, "dims")?
                    } else {
                        1
                    };
                    let set = match dims {
                        1 => mc_qmc::Stratified::new_1d(strata, seed),
                        2 => mc_qmc::Stratified::new_2d(strata, strata, seed),
                        _ => return Err(format!("--dims: {dims} is not 1 or 2")),
                    }
                    .map_err(|e| format!("--strata: {e}"))?;
                    (dims, Arc::new(move |i| point_of::<F, _>(&set, i, dims)))
                }
                "latin-hypercube" => {
                    let dims = count(params, "dims")?;
                    let set = mc_qmc::LatinHypercube::new(
                        to_u32(count(params, "points")?, "points")?,
                        seed,
                    )
                    .map_err(|e| format!("--points: {e}"))?;
                    (dims, Arc::new(move |i| point_of::<F, _>(&set, i, dims)))
                }
                _ => {
                    let dims = count(params, "dims")?;
                    let set = mc_qmc::Independent::new(seed);
                    (dims, Arc::new(move |i| point_of::<F, _>(&set, i, dims)))
                }
            };
            let sampler = DynSampler::new(
                0,
                |_| Point::Many(Vec::new()),
                move |x| match x {
                    Point::Many(v)
                        if v.len() == dims && v.iter().all(|c| *c >= F::ZERO && *c < F::ONE) =>
                    {
                        F::ONE
                    }
                    _ => F::ZERO,
                },
            );
            Built {
                sampler,
                cdf: None,
                pmf: None,
                points: Some(points),
            }
        }
        other => return Err(format!("sampler `{other}` is listed but not wired")),
    })
}

fn point_of<F: Float, S: mc_qmc::PointSet<F>>(
    set: &S,
    index: u64,
    dims: usize,
) -> Result<Vec<F>, String> {
    (0..dims as u32)
        .map(|d| {
            set.sample(index, d)
                .map_err(|e| format!("point {index}: {e}"))
        })
        .collect()
}

/// Checks that `S` is the interface the adapters expect (a compile-time guard).
#[allow(dead_code)]
fn _interfaces<F: Float>() {
    fn is_dir<F: Float, S: Sampler<F, Uniform = [F; 2], Point = F::Vec3>>() {}
    is_dir::<F, mc_hemisphere::CosineHemisphere>();
}
