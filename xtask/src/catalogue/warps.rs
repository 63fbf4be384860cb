//! What the catalogue's 2D warp entries carry ([`Warp2D`]): the instances of the generic checks
//! (`catalogue`'s tests, on mc-hemisphere's `tests/common`) with their bounds, and the subjects
//! of the stress suite's 2D part (`cargo xtask stress --only warps`) with theirs, each subject's
//! f32 warp evaluated next to its f64 twin, compiled for their types.
//!
//! The two lists differ on purpose: the checks run many apertures and exponents through every
//! constructor in both precisions; the stress suite runs one instance per warp on millions of
//! f32 inputs. The bounds are each suite's own (the checks' round trip applies 10⁻³ from the
//! seams, the stress suite's 1/256).

#[cfg(test)]
use mc_core::Float;
use mc_core::Sampler;
use mc_core::glam::{DVec2, DVec3, Vec2, Vec3};

/// What a 2D warp's entry adds to the catalogue.
#[derive(Clone, Copy)]
pub struct Warp2D {
    /// The instances of the generic checks, in f32.
    #[cfg(test)]
    pub checked_f32: fn() -> Vec<Checked<f32>>,
    /// The same instances in f64.
    #[cfg(test)]
    pub checked_f64: fn() -> Vec<Checked<f64>>,
    /// The subjects of the stress suite's 2D part.
    pub stressed: fn() -> Vec<Stressed>,
}

/// A direction warp behind a trait object.
#[cfg(test)]
pub type DynDirection<F> =
    Box<dyn Sampler<F, Uniform = [F; 2], Point = <F as Float>::Vec3> + Send + Sync>;

/// A disk warp behind a trait object.
#[cfg(test)]
pub type DynDisk<F> =
    Box<dyn Sampler<F, Uniform = [F; 2], Point = <F as Float>::Vec2> + Send + Sync>;

/// Where a checked direction warp's samples lie.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg(test)]
pub enum Region {
    /// The upper hemisphere z ≥ 0.
    Hemisphere,
    /// The whole sphere.
    Sphere,
    /// A cap around +z with this 1 − cos θmax.
    Cone(f64),
}

/// One instance of the generic checks.
#[cfg(test)]
pub enum Checked<F: Float> {
    /// A direction warp.
    Direction {
        /// The name in the checks' messages.
        name: String,
        /// The warp.
        warp: DynDirection<F>,
        /// Where its samples lie.
        region: Region,
        /// Relative tolerance of `pdf(sample(u))` against `sample_with_pdf(u).1`.
        pdf_rel_tol: f64,
        /// Bound on `|invert(sample(u)) − u|` in units of ε, away from the seams.
        invert_tol_eps: f64,
        /// Whether the pole is at u₀ = 0 (a polar-type map; u₁ is meaningless there).
        polar: bool,
        /// What the moments are compared with in closed form.
        moments: Moments,
        /// Whether the density depends on z alone: then ∫ pdf dω = 1 is checked in
        /// (1 − cos θ, φ) at three φ, and the means of x and y against 0.
        about_z: bool,
        /// Where the density may be 0 or +∞ at the edge inputs (documented).
        edge_pdf: EdgePdf,
    },
    /// A uniform disk warp (density 1/π on the unit disk); its round trip is checked within
    /// 8 ε, away from the seam and the centre for a polar map.
    Disk {
        /// The name in the checks' messages.
        name: String,
        /// The warp.
        warp: DynDisk<F>,
        /// Whether the centre is at u₀ = 0 (the polar map).
        polar: bool,
    },
}

/// Where a checked direction warp's density may leave (0, ∞), as its docs state.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg(test)]
pub enum EdgePdf {
    /// Finite and positive everywhere.
    Positive,
    /// 0 on the edges u₀ = 0 or u₁ = 0 (the cosine hemisphere).
    ZeroOnAnEdgeAtZero,
    /// +∞ where u₁ is 0 or subnormal (the lat-long map's pole θ = πu₁ = 0).
    InfiniteAtThePole,
}

/// The density a checked direction warp's moments `E[z]`, `E[z²]` are compared with.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg(test)]
pub enum Moments {
    /// Uniform over its region.
    Uniform,
    /// Proportional to cos θ on the hemisphere.
    Cosine,
    /// Proportional to cosⁿ θ on the hemisphere.
    CosinePower(f64),
    /// These `E[z]` and `E[z²]`.
    Closed {
        /// `E[z]`.
        z: f64,
        /// `E[z²]`.
        z_squared: f64,
    },
    /// None known in closed form: the moments are not checked.
    NoClosedForm,
}

/// One evaluation of an f32 warp at an f32 input, next to its f64 twin.
pub struct Evaluation {
    /// The f32 sample, widened (disk points have z = 0).
    pub point: [f64; 3],
    /// Inside the warp's domain.
    pub inside: bool,
    /// `pdf(sample(u))`.
    pub pdf: f32,
    /// The relative difference of `sample_with_pdf` from `(sample, pdf(sample))` (∞ if the
    /// points differ).
    pub consistency: f64,
    /// `invert(sample(u))`.
    pub back: [f32; 2],
    /// The f64 warp at the same input.
    pub reference: [f64; 3],
}

/// A warp's [`Evaluation`] at an input, compiled for its types.
pub type Evaluator = Box<dyn Fn([f32; 2]) -> Evaluation + Send + Sync>;

/// One subject of the stress suite's 2D part.
pub struct Stressed {
    /// The row name in the stress report.
    pub name: String,
    /// The f32 warp and its f64 twin.
    pub eval: Evaluator,
    /// Where the pdf may be 0 (documented).
    pub zero_pdf_allowed: fn([f32; 2]) -> bool,
    /// Where the pdf may be +∞ (documented).
    pub infinite_pdf_allowed: fn([f32; 2]) -> bool,
    /// Where the round-trip bound applies.
    pub round_trip_region: fn([f32; 2]) -> bool,
    /// The round-trip bound in ε = 2⁻²³ (∞: measured only).
    pub round_trip_bound: f64,
    /// The allowed relative mismatch of `sample_with_pdf`'s density.
    pub consistency_limit: f64,
    /// Whether the pole-precision check applies (poles at u₀ → 0).
    pub pole: bool,
}

/// ε of f32.
pub const EPS: f64 = f32::EPSILON as f64;
/// How far from the seam, the poles and the edges the stress suite's round-trip bound applies.
pub const MARGIN: f32 = 1.0 / 256.0;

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

/// The evaluator of a direction warp available in both precisions: inside means unit length
/// within 8 ε and `domain`.
pub fn direction<S32, S64>(
    s32: S32,
    s64: S64,
    domain: impl Fn(Vec3) -> bool + Send + Sync + 'static,
) -> Evaluator
where
    S32: Sampler<f32, Uniform = [f32; 2], Point = Vec3> + Send + Sync + 'static,
    S64: Sampler<f64, Uniform = [f64; 2], Point = DVec3> + Send + Sync + 'static,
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

/// The evaluator of a disk or rectangle warp available in both precisions.
pub fn planar<S32, S64>(
    s32: S32,
    s64: S64,
    domain: impl Fn(Vec2) -> bool + Send + Sync + 'static,
) -> Evaluator
where
    S32: Sampler<f32, Uniform = [f32; 2], Point = Vec2> + Send + Sync + 'static,
    S64: Sampler<f64, Uniform = [f64; 2], Point = DVec2> + Send + Sync + 'static,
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

/// The upper hemisphere.
pub fn in_hemisphere(w: Vec3) -> bool {
    w.z >= 0.0
}

/// The unit disk, within 4 ε.
pub fn in_disk(p: Vec2) -> bool {
    f64::from(p.x) * f64::from(p.x) + f64::from(p.y) * f64::from(p.y) <= 1.0 + 4.0 * EPS
}

/// Away from the seam u₁ ∈ {0, 1} and the pole u₀ = 0.
pub fn away_from_seam_and_pole(u: [f32; 2]) -> bool {
    u[0] >= MARGIN && u[1] >= MARGIN && u[1] <= 1.0 - MARGIN
}

/// Away from the seam and both poles u₀ ∈ {0, 1}.
pub fn away_from_seam_and_poles(u: [f32; 2]) -> bool {
    away_from_seam_and_pole(u) && u[0] <= 1.0 - MARGIN
}

/// Away from the square's edges and its centre.
pub fn away_from_edges_and_centre(u: [f32; 2]) -> bool {
    let inner = |x: f32| (MARGIN..=1.0 - MARGIN).contains(&x);
    inner(u[0]) && inner(u[1]) && ((u[0] - 0.5).abs() >= MARGIN || (u[1] - 0.5).abs() >= MARGIN)
}

/// Away from the square's four edges.
pub fn away_from_edges(u: [f32; 2]) -> bool {
    let inner = |x: f32| (MARGIN..=1.0 - MARGIN).contains(&x);
    inner(u[0]) && inner(u[1])
}

/// Away from the square's edges, its centre lines u₀ = ½ and u₁ = ½ and the diamond
/// |2u₀ − 1| + |2u₁ − 1| = 1: the fold lines of the octahedral equal-area map.
pub fn away_from_edges_and_folds(u: [f32; 2]) -> bool {
    let (a, b) = ((2.0 * u[0] - 1.0).abs(), (2.0 * u[1] - 1.0).abs());
    away_from_edges(u)
        && a >= 2.0 * MARGIN
        && b >= 2.0 * MARGIN
        && (a + b - 1.0).abs() >= 2.0 * MARGIN
}

/// u₁ is 0 or subnormal.
pub fn u1_below_min_positive(u: [f32; 2]) -> bool {
    u[1] < f32::MIN_POSITIVE
}

/// On the edges u₀ = 0 or u₁ = 0.
pub fn on_an_edge_at_zero(u: [f32; 2]) -> bool {
    u[0] == 0.0 || u[1] == 0.0
}

/// Nowhere.
pub fn nowhere(_: [f32; 2]) -> bool {
    false
}

/// Everywhere.
pub fn everywhere(_: [f32; 2]) -> bool {
    true
}

/// No checked instances.
#[cfg(test)]
pub fn no_checked<F: Float>() -> Vec<Checked<F>> {
    Vec::new()
}

/// `warp_2d!(module::checked, module::stressed)`: a [`Warp2D`] from a generic function of the
/// checked instances (`fn checked<F: Float>() -> Vec<Checked<F>>`, compiled for the tests only)
/// and a function of the stress subjects.
macro_rules! warp_2d {
    ($checked:ident, $stressed:ident) => {
        $crate::catalogue::warps::Warp2D {
            #[cfg(test)]
            checked_f32: $checked::<f32>,
            #[cfg(test)]
            checked_f64: $checked::<f64>,
            stressed: $stressed,
        }
    };
}
pub(crate) use warp_2d;
