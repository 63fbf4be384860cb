//! The configurations and the measurement: R replicates per (problem, configuration, N), the
//! RMSE against the closed form, and the wall time per estimate.

use std::time::Instant;

use mc_core::UniformSource;
use mc_core::glam::DVec3;
use mc_inversion::PiecewiseConstant1D;
use mc_qmc::{Halton, HaltonScramble, LatinHypercube, Sequence, Sobol, SobolScramble, Stratified};
use mc_rng::{Pcg32, mix64};
use montecarlo::estimate::{
    Accumulator, DirectLighting, Estimator, LightingStrategy, MisHeuristic, SphereLight, UniformBox,
};

use super::problems::{Genz, Scene, disk, disk_exact};

/// Where the uniforms of one estimate come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SourceKind {
    /// PCG32, one independent stream per replicate.
    Pcg,
    /// Jittered 2D strata on each pair of dimensions (`Stratified::new_2d`, shuffled pairs).
    Stratified,
    /// Latin hypercube.
    Latin,
    /// Owen-scrambled Sobol (Joe–Kuo directions), one scramble per replicate.
    SobolOwen,
    /// Owen-scrambled Halton, one scramble per replicate.
    HaltonOwen,
}

/// The direct-lighting strategies, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// Uniform hemisphere.
    Uniform,
    /// Cosine-weighted hemisphere.
    Cosine,
    /// Uniform in the light's cone.
    LightCone,
    /// Light cone + cosine, power heuristic.
    Mis,
}

/// What one configuration does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// `UniformBox` over the unit cube fed by a source.
    Box(SourceKind),
    /// A product of per-dimension `PiecewiseConstant1D` densities (64 bins, tabulated from the
    /// integrand's 1D factors) on PCG32.
    Importance,
    /// `DirectLighting` with a strategy, fed by a source.
    Lighting(Strategy, SourceKind),
}

/// A named configuration.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    /// The report name.
    pub name: &'static str,
    /// What it runs.
    pub method: Method,
}

impl Config {
    /// Whether this configuration is plain Monte Carlo on PCG32 (the −1/2 slope target).
    pub fn is_plain(&self) -> bool {
        matches!(
            self.method,
            Method::Box(SourceKind::Pcg) | Method::Lighting(Strategy::Uniform, SourceKind::Pcg)
        )
    }

    /// Whether this is RQMC with Owen-scrambled Sobol.
    pub fn is_owen_sobol(&self) -> bool {
        matches!(
            self.method,
            Method::Box(SourceKind::SobolOwen) | Method::Lighting(_, SourceKind::SobolOwen)
        )
    }
}

const fn box_config(name: &'static str, source: SourceKind) -> Config {
    Config {
        name,
        method: Method::Box(source),
    }
}

/// The box configurations, importance sampling excluded.
pub const BOX_CONFIGS: [Config; 5] = [
    box_config("plain MC (PCG32)", SourceKind::Pcg),
    box_config("stratified (2D jitter)", SourceKind::Stratified),
    box_config("Latin hypercube", SourceKind::Latin),
    box_config("RQMC Owen Sobol", SourceKind::SobolOwen),
    box_config("RQMC Owen Halton", SourceKind::HaltonOwen),
];

/// Importance sampling on PCG32.
pub const IMPORTANCE: Config = Config {
    name: "importance (product PiecewiseConstant1D, PCG32)",
    method: Method::Importance,
};

/// The lighting configurations of a scene.
pub fn lighting_configs(scene: Scene) -> Vec<Config> {
    let l = |name, strategy, source| Config {
        name,
        method: Method::Lighting(strategy, source),
    };
    let mut configs = vec![
        l(
            "uniform hemisphere (PCG32)",
            Strategy::Uniform,
            SourceKind::Pcg,
        ),
        l(
            "cosine hemisphere (PCG32)",
            Strategy::Cosine,
            SourceKind::Pcg,
        ),
    ];
    if scene == Scene::SphereLight30 {
        configs.push(l(
            "light cone (PCG32)",
            Strategy::LightCone,
            SourceKind::Pcg,
        ));
        configs.push(l("MIS power (PCG32)", Strategy::Mis, SourceKind::Pcg));
        configs.push(l(
            "MIS power (Owen Sobol)",
            Strategy::Mis,
            SourceKind::SobolOwen,
        ));
    }
    configs.push(l(
        "uniform hemisphere (Owen Sobol)",
        Strategy::Uniform,
        SourceKind::SobolOwen,
    ));
    configs
}

/// A problem of the study.
#[derive(Clone, Debug)]
pub enum Problem {
    /// A Genz integrand on the unit cube.
    Genz(Genz),
    /// The 2D disk indicator.
    Disk,
    /// A hemisphere scene.
    Scene(Scene),
}

impl Problem {
    /// The report name.
    pub fn name(&self) -> String {
        match self {
            Problem::Genz(g) => format!("Genz {} d={}", g.family.name(), g.dimensions()),
            Problem::Disk => "disk indicator d=2 (discontinuous)".into(),
            Problem::Scene(s) => format!("hemisphere: {}", s.name()),
        }
    }

    /// The exact value.
    pub fn exact(&self) -> f64 {
        match self {
            Problem::Genz(g) => g.exact(),
            Problem::Disk => disk_exact(),
            Problem::Scene(s) => s.exact(),
        }
    }

    /// The configurations that apply.
    pub fn configs(&self) -> Vec<Config> {
        match self {
            Problem::Genz(g) => {
                let mut c = BOX_CONFIGS.to_vec();
                if g.family.is_separable() {
                    c.push(IMPORTANCE);
                }
                c
            }
            Problem::Disk => BOX_CONFIGS.to_vec(),
            Problem::Scene(s) => lighting_configs(*s),
        }
    }
}

/// One N of one configuration.
#[derive(Clone, Copy, Debug)]
pub struct Level {
    /// Samples per estimate.
    pub n: u64,
    /// √(mean over replicates of (estimate − exact)²).
    pub rmse: f64,
    /// RMSE / |exact|.
    pub relative_rmse: f64,
    /// Median wall time of one estimate over the replicates (source set-up included), seconds.
    pub seconds: f64,
}

/// One configuration on one problem.
#[derive(Clone, Debug)]
pub struct Series {
    /// The configuration.
    pub config: Config,
    /// Its levels, increasing N.
    pub levels: Vec<Level>,
}

/// Per-problem state reused across replicates (importance tables, lights).
pub struct Prepared {
    importance: Vec<PiecewiseConstant1D<f64>>,
    light: SphereLight<f64>,
}

/// Tabulates what a problem needs once (not timed: a renderer builds its tables once).
pub fn prepare(problem: &Problem) -> Result<Prepared, String> {
    let importance = match problem {
        Problem::Genz(g) if g.family.is_separable() => (0..g.dimensions())
            .map(|i| {
                let bins = 64;
                let values: Vec<f64> = (0..bins)
                    .map(|b| g.factor(i, (b as f64 + 0.5) / bins as f64))
                    .collect();
                PiecewiseConstant1D::new(&values, 0.0, 1.0).map_err(|e| e.to_string())
            })
            .collect::<Result<_, _>>()?,
        _ => Vec::new(),
    };
    let light = SphereLight::new(DVec3::Z, 0.25).map_err(|e| e.to_string())?;
    Ok(Prepared { importance, light })
}

/// ∫ f over the unit cube by a product of 1D importance densities: 1/N Σ f(X)/Π pᵢ(Xᵢ).
struct ProductImportance<'a, const D: usize> {
    genz: &'a Genz,
    densities: &'a [PiecewiseConstant1D<f64>],
}

impl<const D: usize> Estimator<f64> for ProductImportance<'_, D> {
    fn accumulate<S: UniformSource<f64> + ?Sized>(
        &mut self,
        source: &mut S,
        first_index: u64,
        count: u64,
        into: &mut Accumulator,
    ) {
        let mut point = [0.0f64; D];
        for index in first_index..first_index + count {
            source.start_sample(index);
            let mut pdf = 1.0;
            for (x, density) in point.iter_mut().zip(self.densities) {
                let (value, p) = density.sample_with_pdf(source.next_1d());
                *x = value;
                pdf *= p;
            }
            into.push(self.genz.eval(&point) / pdf);
        }
    }
}

/// The source of kind `kind` for replicate seed `seed` and `n` points, handed to `body`.
macro_rules! with_source {
    ($kind:expr, $seed:expr, $n:expr, |$s:ident| $body:expr) => {{
        let n32 = u32::try_from($n).map_err(|_| format!("N = {} does not fit u32", $n))?;
        match $kind {
            SourceKind::Pcg => {
                let mut $s = Pcg32::from_seed_and_index($seed, 0);
                Ok($body)
            }
            SourceKind::Stratified => {
                let (x, y) = grid(n32);
                let mut $s =
                    Sequence::new(Stratified::new_2d(x, y, $seed).map_err(|e| e.to_string())?);
                let value = $body;
                check(&$s).map(|()| value)
            }
            SourceKind::Latin => {
                let mut $s =
                    Sequence::new(LatinHypercube::new(n32, $seed).map_err(|e| e.to_string())?);
                let value = $body;
                check(&$s).map(|()| value)
            }
            SourceKind::SobolOwen => {
                let mut $s = Sequence::new(Sobol::new(SobolScramble::Owen, $seed));
                let value = $body;
                check(&$s).map(|()| value)
            }
            SourceKind::HaltonOwen => {
                let mut $s = Sequence::new(Halton::new(HaltonScramble::Owen, $seed));
                let value = $body;
                check(&$s).map(|()| value)
            }
        }
    }};
}

/// The Owen-scrambled Sobol source of one replicate, as the adaptive RQMC run uses it: strict,
/// since the run owns and drops it, so that running out of dimensions or points makes NaN
/// terms (and the run's `NonFiniteTerms` error) instead of a silent fallback.
pub fn sobol_source(seed: u64) -> Sequence<Sobol> {
    Sequence::strict(Sobol::new(SobolScramble::Owen, seed))
}

fn check<P>(source: &Sequence<P>) -> Result<(), String> {
    match source.error() {
        None => Ok(()),
        Some(e) => Err(format!("point set error: {e}")),
    }
}

/// `n = 2^k` cells as 2^⌈k/2⌉ × 2^⌊k/2⌋.
fn grid(n: u32) -> (u32, u32) {
    let k = n.trailing_zeros();
    if n.is_power_of_two() {
        (1 << k.div_ceil(2), 1 << (k / 2))
    } else {
        (n, 1)
    }
}

fn box_value<const D: usize, S: UniformSource<f64>>(genz: &Genz, source: &mut S, n: u64) -> f64 {
    let mut estimator = UniformBox::new([0.0; D], [1.0; D], |p: &[f64; D]| genz.eval(p))
        .expect("the unit cube is a valid domain");
    estimator.estimate(source, n).value
}

/// The estimator of a Genz integrand on the unit cube, as the adaptive runs use it.
pub fn genz_box<const D: usize>(genz: &Genz) -> impl Estimator<f64> + '_ {
    UniformBox::new([0.0; D], [1.0; D], move |p: &[f64; D]| genz.eval(p))
        .expect("the unit cube is a valid domain")
}

fn genz_value<S: UniformSource<f64>>(genz: &Genz, source: &mut S, n: u64) -> Result<f64, String> {
    match genz.dimensions() {
        2 => Ok(box_value::<2, S>(genz, source, n)),
        5 => Ok(box_value::<5, S>(genz, source, n)),
        10 => Ok(box_value::<10, S>(genz, source, n)),
        d => Err(format!("no instantiation for d = {d}")),
    }
}

fn importance_value<S: UniformSource<f64>>(
    genz: &Genz,
    densities: &[PiecewiseConstant1D<f64>],
    source: &mut S,
    n: u64,
) -> Result<f64, String> {
    macro_rules! run {
        ($d:literal) => {
            Ok(ProductImportance::<$d> { genz, densities }
                .estimate(source, n)
                .value)
        };
    }
    match genz.dimensions() {
        2 => run!(2),
        5 => run!(5),
        10 => run!(10),
        d => Err(format!("no instantiation for d = {d}")),
    }
}

fn lighting_value<S: UniformSource<f64>>(
    scene: Scene,
    strategy: Strategy,
    light: SphereLight<f64>,
    source: &mut S,
    n: u64,
) -> f64 {
    let strategy = match strategy {
        Strategy::Uniform => LightingStrategy::UniformHemisphere,
        Strategy::Cosine => LightingStrategy::CosineHemisphere,
        Strategy::LightCone => LightingStrategy::LightCone(light),
        Strategy::Mis => LightingStrategy::MultipleImportance(light, MisHeuristic::Power),
    };
    // cos 30° = √3/2: the light covers cos θ ≥ √0.75.
    let cos_alpha = 0.75f64.sqrt();
    match scene {
        Scene::UniformEnvironment => {
            DirectLighting::new(strategy, |_w: DVec3| 1.0)
                .estimate(source, n)
                .value
        }
        Scene::SphereLight30 => {
            DirectLighting::new(
                strategy,
                |w: DVec3| {
                    if w.z >= cos_alpha { 1.0 } else { 0.0 }
                },
            )
            .estimate(source, n)
            .value
        }
    }
}

/// One estimate with `n` samples for replicate seed `seed`.
pub fn estimate_once(
    problem: &Problem,
    prepared: &Prepared,
    config: &Config,
    seed: u64,
    n: u64,
) -> Result<f64, String> {
    match (problem, config.method) {
        (Problem::Genz(g), Method::Box(kind)) => {
            with_source!(kind, seed, n, |s| genz_value(g, &mut s, n)?)
        }
        (Problem::Genz(g), Method::Importance) => {
            let mut s = Pcg32::from_seed_and_index(seed, 0);
            importance_value(g, &prepared.importance, &mut s, n)
        }
        (Problem::Disk, Method::Box(kind)) => with_source!(kind, seed, n, |s| {
            let mut estimator =
                UniformBox::new([0.0; 2], [1.0; 2], disk).map_err(|e| e.to_string())?;
            estimator.estimate(&mut s, n).value
        }),
        (Problem::Scene(scene), Method::Lighting(strategy, kind)) => {
            with_source!(kind, seed, n, |s| {
                lighting_value(*scene, strategy, prepared.light, &mut s, n)
            })
        }
        _ => Err(format!(
            "{} does not apply to {}",
            config.name,
            problem.name()
        )),
    }
}

/// The seed of replicate `replicate` of configuration `config` on problem `problem`.
pub fn replicate_seed(base: u64, problem: usize, config: usize, replicate: u64) -> u64 {
    mix64(base ^ mix64(((problem as u64) << 40) ^ ((config as u64) << 24) ^ replicate))
}

/// Runs one configuration at every N: R replicates each, RMSE and mean time per estimate.
/// Stops early once the next level's R estimates would take more than `budget_seconds`.
#[allow(clippy::too_many_arguments)]
pub fn measure(
    problem: &Problem,
    problem_index: usize,
    prepared: &Prepared,
    config_index: usize,
    config: &Config,
    sizes: &[u64],
    replicates: u64,
    base_seed: u64,
    budget_seconds: f64,
) -> Result<Series, String> {
    let exact = problem.exact();
    let mut levels = Vec::with_capacity(sizes.len());
    for &n in sizes {
        let mut squared = 0.0;
        let mut seconds = 0.0;
        let mut times = Vec::with_capacity(replicates as usize);
        for r in 0..replicates {
            let seed = replicate_seed(base_seed, problem_index, config_index, r);
            let start = Instant::now();
            let value = estimate_once(problem, prepared, config, seed, n)?;
            let elapsed = start.elapsed().as_secs_f64();
            seconds += elapsed;
            times.push(elapsed);
            let error = std::hint::black_box(value) - exact;
            squared += error * error;
        }
        let rmse = (squared / replicates as f64).sqrt();
        levels.push(Level {
            n,
            rmse,
            relative_rmse: rmse / exact.abs(),
            seconds: {
                // The median: robust to the preemptions of a shared machine.
                times.sort_by(f64::total_cmp);
                times[times.len() / 2]
            },
        });
        // The next level costs about twice this one: stop before it would blow the budget.
        if 2.0 * seconds > budget_seconds {
            break;
        }
    }
    Ok(Series {
        config: *config,
        levels,
    })
}
