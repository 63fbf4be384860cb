//! The catalogue: every sampler of the workspace, listed once. Each entry carries its name and
//! parameters (what `cargo xtask sample` and `--list` show), its builder from parsed parameters,
//! and its validation cases (what `cargo xtask validate` runs), both generic over the precision.

mod distributions;
mod geometry;
pub(crate) mod hemisphere;
mod inversion;
mod lobes;
mod qmc;
pub mod references;
pub mod warps;

#[cfg(test)]
mod continuous_checks;
#[cfg(test)]
mod hook_coverage;
#[cfg(test)]
mod warp_checks;

use crate::registry::{Built, CliFloat, Param, Params};
use crate::suite::Sizes;
use mc_validate::suite::Case;
pub use references::{Continuous1D, Swept};
pub use warps::Warp2D;

/// Builds an entry's sampler in precision `F` from its parameters and a seed (the seed matters
/// only to randomized point sets).
pub type Builder<F> = fn(&Params, u64) -> Result<Built<F>, String>;

/// An entry's validation cases in precision `F`.
pub type Cases<F> = fn(Sizes) -> Vec<Case<F>>;

/// One sampler (or family of point sets) of the catalogue.
pub struct Entry {
    /// The command-line name.
    pub name: &'static str,
    /// Its parameters.
    pub params: &'static [Param],
    pub(crate) build_f32: Builder<f32>,
    pub(crate) build_f64: Builder<f64>,
    pub(crate) cases_f32: Cases<f32>,
    pub(crate) cases_f64: Cases<f64>,
    /// For a continuous 1D sampler: its stated bound and the parameter sets of the generic
    /// checks (`catalogue`'s tests) and of the exhaustive f32 sweep (`cargo xtask stress`).
    pub continuous: Option<Continuous1D>,
    /// For a 2D warp: the instances of the generic checks (`catalogue`'s tests) and the
    /// subjects of the stress suite's 2D part (`cargo xtask stress --only warps`).
    pub warp: Option<Warp2D>,
    /// For an entry that draws directions or points of the plane but carries no [`Warp2D`],
    /// or a direction entry whose hook has no instances of the generic checks: why not
    /// (`catalogue`'s tests require one or the other).
    #[cfg(test)]
    pub no_warp: Option<&'static str>,
}

/// A parameter that must be given.
const fn required(name: &'static str, shape: &'static str) -> Param {
    Param {
        name,
        shape,
        optional: false,
    }
}

/// A parameter that may be left out.
const fn optional(name: &'static str, shape: &'static str) -> Param {
    Param {
        name,
        shape,
        optional: true,
    }
}

/// `entry!(name, [params], module::builder, module::cases)`: both precisions of a generic
/// builder and a generic case list; a continuous 1D sampler adds
/// `, continuous: module::CONSTANT` (its [`Continuous1D`]), a 2D warp `, warp: module::CONSTANT`
/// (its [`Warp2D`]), a direction or planar sampler without one `, no_warp: "why"` (and a hook
/// without the generic checks `, warp: module::CONSTANT, no_warp: "why"`).
macro_rules! entry {
    ($name:literal, [$($param:expr),* $(,)?], $module:ident::$build:ident, $cases_module:ident::$cases:ident) => {
        entry!(@ $name, [$($param),*], $module::$build, $cases_module::$cases, None, None, None)
    };
    ($name:literal, [$($param:expr),* $(,)?], $module:ident::$build:ident, $cases_module:ident::$cases:ident, continuous: $hook_module:ident::$hook:ident) => {
        entry!(@ $name, [$($param),*], $module::$build, $cases_module::$cases, Some($hook_module::$hook), None, None)
    };
    ($name:literal, [$($param:expr),* $(,)?], $module:ident::$build:ident, $cases_module:ident::$cases:ident, warp: $hook_module:ident::$hook:ident) => {
        entry!(@ $name, [$($param),*], $module::$build, $cases_module::$cases, None, Some($hook_module::$hook), None)
    };
    ($name:literal, [$($param:expr),* $(,)?], $module:ident::$build:ident, $cases_module:ident::$cases:ident, warp: $hook_module:ident::$hook:ident, no_warp: $why:literal) => {
        entry!(@ $name, [$($param),*], $module::$build, $cases_module::$cases, None, Some($hook_module::$hook), Some($why))
    };
    ($name:literal, [$($param:expr),* $(,)?], $module:ident::$build:ident, $cases_module:ident::$cases:ident, no_warp: $why:literal) => {
        entry!(@ $name, [$($param),*], $module::$build, $cases_module::$cases, None, None, Some($why))
    };
    (@ $name:literal, [$($param:expr),*], $module:ident::$build:ident, $cases_module:ident::$cases:ident, $continuous:expr, $warp:expr, $no_warp:expr) => {
        Entry {
            name: $name,
            params: &[$($param),*],
            build_f32: $module::$build::<f32>,
            build_f64: $module::$build::<f64>,
            cases_f32: $cases_module::$cases::<f32>,
            cases_f64: $cases_module::$cases::<f64>,
            continuous: $continuous,
            warp: $warp,
            #[cfg(test)]
            no_warp: $no_warp,
        }
    };
}

/// Every sampler, in `--list` order.
pub const ENTRIES: &[Entry] = &[
    entry!(
        "exponential",
        [required("rate", "")],
        inversion::exponential,
        inversion::exponential_cases,
        continuous: inversion::EXPONENTIAL_1D
    ),
    entry!(
        "power-law",
        [required("exponent", "")],
        inversion::power_law,
        inversion::power_law_cases,
        continuous: inversion::POWER_LAW_1D
    ),
    entry!(
        "truncated-exponential",
        [required("rate", ""), required("max", "")],
        inversion::truncated_exponential,
        inversion::truncated_exponential_cases,
        continuous: inversion::TRUNCATED_EXPONENTIAL_1D
    ),
    entry!(
        "linear",
        [required("a", ""), required("b", "")],
        inversion::linear,
        inversion::linear_cases,
        continuous: inversion::LINEAR_1D
    ),
    entry!(
        "tent",
        [required("radius", "")],
        inversion::tent,
        inversion::tent_cases,
        continuous: inversion::TENT_1D
    ),
    entry!(
        "piecewise-constant",
        [
            required("values", " v1,v2,..."),
            optional("min", ""),
            optional("max", "")
        ],
        inversion::piecewise_constant,
        inversion::piecewise_constant_cases,
        continuous: inversion::PIECEWISE_CONSTANT_1D
    ),
    entry!(
        "piecewise-linear",
        [
            required("values", " v1,v2,..."),
            optional("min", ""),
            optional("max", "")
        ],
        inversion::piecewise_linear,
        inversion::piecewise_linear_cases,
        continuous: inversion::PIECEWISE_LINEAR_1D
    ),
    entry!(
        "alias",
        [required("weights", " w1,w2,...")],
        inversion::alias,
        inversion::alias_cases
    ),
    entry!(
        "piecewise-constant-2d",
        [
            required("values", " ..."),
            required("width", " W"),
            required("height", " H")
        ],
        inversion::piecewise_constant_2d,
        inversion::piecewise_constant_2d_cases,
        warp: inversion::PIECEWISE_CONSTANT_2D_2D
    ),
    entry!(
        "uniform-hemisphere",
        [],
        hemisphere::uniform_hemisphere,
        hemisphere::uniform_hemisphere_cases,
        warp: hemisphere::UNIFORM_HEMISPHERE_2D
    ),
    entry!(
        "cosine-hemisphere",
        [],
        hemisphere::cosine_hemisphere,
        hemisphere::cosine_hemisphere_cases,
        warp: hemisphere::COSINE_HEMISPHERE_2D
    ),
    entry!(
        "uniform-sphere",
        [],
        hemisphere::uniform_sphere,
        hemisphere::uniform_sphere_cases,
        warp: hemisphere::UNIFORM_SPHERE_2D
    ),
    entry!(
        "cone",
        [required("cos-max", " C")],
        hemisphere::cone,
        hemisphere::cone_cases,
        warp: hemisphere::CONE_2D
    ),
    entry!(
        "cosine-power",
        [required("exponent", " N")],
        hemisphere::cosine_power,
        hemisphere::cosine_power_cases,
        warp: hemisphere::COSINE_POWER_2D
    ),
    entry!(
        "concentric-disk",
        [],
        hemisphere::concentric_disk,
        hemisphere::concentric_disk_cases,
        warp: hemisphere::CONCENTRIC_DISK_2D
    ),
    entry!(
        "polar-disk",
        [],
        hemisphere::polar_disk,
        hemisphere::polar_disk_cases,
        warp: hemisphere::POLAR_DISK_2D
    ),
    entry!(
        "normal",
        [required("mean", ""), required("sigma", "")],
        distributions::normal,
        distributions::normal_cases,
        continuous: distributions::NORMAL_1D
    ),
    entry!(
        "log-normal",
        [required("mu", ""), required("sigma", "")],
        distributions::log_normal,
        distributions::log_normal_cases,
        continuous: distributions::LOG_NORMAL_1D
    ),
    entry!(
        "logistic",
        [required("mean", ""), required("scale", "")],
        distributions::logistic,
        distributions::logistic_cases,
        continuous: distributions::LOGISTIC_1D
    ),
    entry!(
        "trimmed-logistic",
        [
            required("scale", ""),
            required("min", ""),
            required("max", "")
        ],
        distributions::trimmed_logistic,
        distributions::trimmed_logistic_cases,
        continuous: distributions::TRIMMED_LOGISTIC_1D
    ),
    entry!(
        "irregular-piecewise-linear",
        [
            required("positions", " x1,x2,..."),
            required("values", " v1,v2,...")
        ],
        distributions::irregular_piecewise_linear,
        distributions::irregular_piecewise_linear_cases,
        continuous: distributions::IRREGULAR_PIECEWISE_LINEAR_1D
    ),
    entry!(
        "bilinear",
        [required("corners", " v00,v10,v01,v11")],
        distributions::bilinear,
        distributions::bilinear_cases,
        warp: distributions::BILINEAR_2D
    ),
    entry!(
        "piecewise-bilinear-2d",
        [
            required("values", " ..."),
            required("columns", " C"),
            required("rows", " R")
        ],
        distributions::piecewise_bilinear_2d,
        distributions::piecewise_bilinear_2d_cases,
        warp: distributions::PIECEWISE_BILINEAR_2D_2D
    ),
    entry!(
        "conditional-bilinear-2d",
        [required("values", " 9 per slice"), required("theta", " T")],
        distributions::conditional_bilinear_2d,
        distributions::conditional_bilinear_2d_cases,
        no_warp: "a slice `at(θ)` borrows its table, which the stress evaluators (owned, 'static) cannot hold; no stress subject yet"
    ),
    entry!(
        "weighted-reservoir",
        [required("weights", " w1,w2,...")],
        distributions::weighted_reservoir,
        distributions::weighted_reservoir_cases
    ),
    entry!(
        "ggx",
        [
            required("alpha-x", " A"),
            optional("alpha-y", " A"),
            optional("wo", " x,y,z")
        ],
        lobes::ggx,
        lobes::ggx_cases,
        warp: lobes::GGX_2D,
        no_warp: "stress only: no round-trip bound is stated and the error grows toward u₀ → 1 (the cap's antipode; 133ε at u₀ = 0.995 for α = 1 at grazing, f64)"
    ),
    entry!(
        "ggx-reflection",
        [
            required("alpha-x", " A"),
            optional("alpha-y", " A"),
            optional("wo", " x,y,z")
        ],
        lobes::ggx_reflection,
        lobes::ggx_reflection_cases,
        warp: lobes::GGX_REFLECTION_2D,
        no_warp: "stress only: the round trip is the visible normals' (no bound stated; it grows toward u₀ → 1)"
    ),
    entry!(
        "beckmann",
        [
            required("alpha-x", " A"),
            optional("alpha-y", " A"),
            optional("wo", " x,y,z")
        ],
        lobes::beckmann,
        lobes::beckmann_cases,
        warp: lobes::BECKMANN_2D
    ),
    entry!(
        "henyey-greenstein",
        [required("g", " G")],
        lobes::henyey_greenstein,
        lobes::henyey_greenstein_cases,
        warp: lobes::HENYEY_GREENSTEIN_2D
    ),
    entry!(
        "von-mises-fisher",
        [required("kappa", " K")],
        lobes::von_mises_fisher,
        lobes::von_mises_fisher_cases,
        warp: lobes::VON_MISES_FISHER_2D
    ),
    entry!(
        "triangle",
        [],
        geometry::triangle,
        geometry::triangle_cases,
        no_warp: "barycentrics with density 2 on the reference triangle: neither a direction nor a uniform disk"
    ),
    entry!(
        "triangle-surface",
        [
            required("p0", " x,y,z"),
            required("p1", " x,y,z"),
            required("p2", " x,y,z")
        ],
        geometry::triangle_surface,
        geometry::triangle_surface_cases,
        no_warp: "a point of a surface in 3D (density per unit area), not a unit direction"
    ),
    entry!(
        "spherical-triangle",
        [
            required("a", " x,y,z"),
            required("b", " x,y,z"),
            required("c", " x,y,z")
        ],
        geometry::spherical_triangle,
        geometry::spherical_triangle_cases,
        warp: geometry::SPHERICAL_TRIANGLE_2D
    ),
    entry!(
        "spherical-rectangle",
        [
            required("corner", " x,y,z"),
            required("edge-x", " x,y,z"),
            required("edge-y", " x,y,z")
        ],
        geometry::spherical_rectangle,
        geometry::spherical_rectangle_cases,
        warp: geometry::SPHERICAL_RECTANGLE_2D
    ),
    entry!(
        "equal-area-sphere",
        [],
        geometry::equal_area_sphere,
        geometry::equal_area_sphere_cases,
        warp: geometry::EQUAL_AREA_SPHERE_2D
    ),
    entry!(
        "lat-long",
        [optional("up", " x,y,z")],
        geometry::lat_long,
        geometry::lat_long_cases,
        warp: geometry::LAT_LONG_2D
    ),
    entry!(
        "uniform",
        [required("dims", " D")],
        qmc::uniform,
        qmc::no_cases
    ),
    entry!(
        "sobol",
        [
            required("dims", " D"),
            optional("scramble", " none|xor|owen")
        ],
        qmc::sobol,
        qmc::sobol_cases
    ),
    entry!(
        "halton",
        [
            required("dims", " D"),
            optional("scramble", " none|permute|owen")
        ],
        qmc::halton,
        qmc::halton_cases
    ),
    entry!(
        "owen-sobol",
        [required("dims", " D")],
        qmc::owen_sobol,
        qmc::owen_sobol_cases
    ),
    entry!(
        "kronecker",
        [required("dims", " D")],
        qmc::kronecker,
        qmc::kronecker_cases
    ),
    entry!(
        "stratified",
        [required("strata", " N"), optional("dims", " 1|2")],
        qmc::stratified,
        qmc::stratified_cases
    ),
    entry!(
        "latin-hypercube",
        [required("points", " N"), required("dims", " D")],
        qmc::latin_hypercube,
        qmc::latin_hypercube_cases
    ),
    entry!(
        "independent",
        [required("dims", " D")],
        qmc::independent,
        qmc::independent_cases
    ),
];

/// The entry named `name`, or the error that says which names exist and which is closest.
pub fn find(name: &str) -> Result<&'static Entry, String> {
    if let Some(entry) = ENTRIES.iter().find(|e| e.name == name) {
        return Ok(entry);
    }
    Err(format!(
        "unknown sampler `{name}`{} (see `cargo xtask sample --list`)",
        crate::cli::suggestion(name, ENTRIES.iter().map(|e| e.name))
    ))
}

/// The mutants of the newer families (the older ones are in [`crate::suite::mutants`]).
pub fn mutants<F: CliFloat>(sizes: Sizes) -> Vec<Case<F>> {
    lobes::mutants(sizes)
}

/// The continuous 1D entries with what they add, in catalogue order.
pub fn continuous_1d() -> impl Iterator<Item = (&'static Entry, &'static Continuous1D)> {
    ENTRIES
        .iter()
        .filter_map(|e| e.continuous.as_ref().map(|c| (e, c)))
}

/// The 2D warp entries with what they add, in catalogue order.
pub fn warps_2d() -> impl Iterator<Item = (&'static Entry, &'static Warp2D)> {
    ENTRIES
        .iter()
        .filter_map(|e| e.warp.as_ref().map(|w| (e, w)))
}

/// Every entry's validation cases in precision `F`, in catalogue order.
pub fn cases<F: CliFloat>(sizes: Sizes) -> Vec<Case<F>> {
    ENTRIES.iter().flat_map(|e| F::cases(e)(sizes)).collect()
}
