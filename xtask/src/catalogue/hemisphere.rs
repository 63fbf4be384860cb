//! mc-hemisphere's warps: builders and validation cases (χ² on equal-area grids), and their
//! [`Warp2D`] hooks (the instances of the generic checks and the stress subjects).

use crate::registry::{Built, CliFloat, Params, scalar};
use crate::suite::{Sizes, case};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, PolarDisk, UniformCone, UniformHemisphere,
    UniformSphere,
};
use mc_validate::Domain;
use mc_validate::erased::DynSampler;
use mc_validate::suite::{Case, Check};

#[cfg(test)]
use super::warps::{Checked, DynDirection, EdgePdf, Moments, Region};
use super::warps::{
    EPS, Stressed, Warp2D, away_from_edges_and_centre, away_from_seam_and_pole,
    away_from_seam_and_poles, direction, in_disk, in_hemisphere, nowhere, on_an_edge_at_zero,
    planar, warp_2d,
};
#[cfg(test)]
use mc_core::Float;

pub fn uniform_hemisphere<F: CliFloat>(_: &Params, _: u64) -> Result<Built<F>, String> {
    Ok(Built::of(DynSampler::direction(UniformHemisphere)))
}

pub fn uniform_hemisphere_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>("uniform-hemisphere", &[]);
    c.checks
        .push((Check::Grid(Domain::hemisphere(16, 32)), s.chi2));
    vec![c]
}

pub fn cosine_hemisphere<F: CliFloat>(_: &Params, _: u64) -> Result<Built<F>, String> {
    Ok(Built::of(DynSampler::direction(CosineHemisphere)))
}

pub fn cosine_hemisphere_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>("cosine-hemisphere", &[]);
    c.checks
        .push((Check::Grid(Domain::hemisphere(16, 32)), s.chi2));
    c.second_level.push((0, s.seeds / 2, s.per_seed * 5));
    vec![c]
}

pub fn uniform_sphere<F: CliFloat>(_: &Params, _: u64) -> Result<Built<F>, String> {
    Ok(Built::of(DynSampler::direction(UniformSphere)))
}

pub fn uniform_sphere_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>("uniform-sphere", &[]);
    c.checks.push((Check::Grid(Domain::sphere(32, 32)), s.chi2));
    vec![c]
}

pub fn cone<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let cone = UniformCone::new(scalar::<F>(p, "cos-max")?).map_err(|x| format!("cone: {x}"))?;
    Ok(Built::of(DynSampler::direction(cone)))
}

pub fn cone_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    [("0.8", 16), ("0.99999", 8), ("-0.5", 24)]
        .iter()
        .map(|&(cos_max, bands)| {
            // The grid's edge is the cap's edge as F rounds it, so that no jump falls inside a cell.
            let rounded: f64 = cos_max.parse::<F>().map(|c| c.into_f64()).unwrap_or(0.0);
            let (mut c, _) = case::<F>("cone", &[("cos-max", cos_max)]);
            c.checks
                .push((Check::Grid(Domain::cone(rounded, bands, 32)), s.chi2));
            c
        })
        .collect()
}

pub fn cosine_power<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let lobe = CosinePowerLobe::new(scalar::<F>(p, "exponent")?)
        .map_err(|x| format!("cosine-power: {x}"))?;
    Ok(Built::of(DynSampler::direction(lobe)))
}

/// Bands of a sphere grid for lobes sharp around +z: the lower hemisphere as one band, then
/// edges at 1 − z = 0.2·0.6ⁱ on a geometric scale.
pub fn sharp_lobe_domain(phi_bins: usize) -> Domain {
    let mut z_edges = vec![-1.0, 0.0];
    let mut edges: Vec<f64> = (0..=14).map(|i| 1.0 - 0.2 * 0.6f64.powi(i)).collect();
    edges.push(1.0);
    z_edges.extend(edges.into_iter().filter(|&z| z > 0.0));
    Domain::Sphere { z_edges, phi_bins }
}

pub fn cosine_power_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    ["1", "5", "200"]
        .iter()
        .map(|&exponent| {
            let (mut c, _) = case::<F>("cosine-power", &[("exponent", exponent)]);
            let domain = if exponent == "200" {
                sharp_lobe_domain(16)
            } else {
                Domain::hemisphere(16, 32)
            };
            c.checks.push((Check::Grid(domain), s.chi2));
            c
        })
        .collect()
}

pub fn concentric_disk<F: CliFloat>(_: &Params, _: u64) -> Result<Built<F>, String> {
    Ok(Built::of(DynSampler::planar(ConcentricDisk)))
}

pub fn polar_disk<F: CliFloat>(_: &Params, _: u64) -> Result<Built<F>, String> {
    Ok(Built::of(DynSampler::planar(PolarDisk)))
}

fn disk_case<F: CliFloat>(name: &str, s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>(name, &[]);
    c.checks.push((Check::Grid(Domain::disk(16, 32)), s.chi2));
    vec![c]
}

pub fn concentric_disk_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    disk_case("concentric-disk", s)
}

pub fn polar_disk_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    disk_case("polar-disk", s)
}

// --- the 2D hooks: the generic checks' instances and the stress subjects ---------------------

/// The uniform hemisphere's [`Warp2D`].
pub const UNIFORM_HEMISPHERE_2D: Warp2D =
    warp_2d!(uniform_hemisphere_checked, uniform_hemisphere_stressed);
/// The cosine hemisphere's [`Warp2D`].
pub const COSINE_HEMISPHERE_2D: Warp2D =
    warp_2d!(cosine_hemisphere_checked, cosine_hemisphere_stressed);
/// The uniform sphere's [`Warp2D`].
pub const UNIFORM_SPHERE_2D: Warp2D = warp_2d!(uniform_sphere_checked, uniform_sphere_stressed);
/// The cone's [`Warp2D`].
pub const CONE_2D: Warp2D = warp_2d!(cone_checked, cone_stressed);
/// The cosine-power lobe's [`Warp2D`].
pub const COSINE_POWER_2D: Warp2D = warp_2d!(cosine_power_checked, cosine_power_stressed);
/// The concentric disk's [`Warp2D`].
pub const CONCENTRIC_DISK_2D: Warp2D = warp_2d!(concentric_disk_checked, concentric_disk_stressed);
/// The polar disk's [`Warp2D`].
pub const POLAR_DISK_2D: Warp2D = warp_2d!(polar_disk_checked, polar_disk_stressed);

/// A direction instance of the checks whose density depends on z alone and is positive on
/// the edges.
#[cfg(test)]
fn checked_direction<F: Float>(
    name: &str,
    warp: DynDirection<F>,
    region: Region,
    pdf_rel_tol: f64,
    invert_tol_eps: f64,
    polar: bool,
    moments: Moments,
) -> Checked<F> {
    Checked::Direction {
        name: name.to_string(),
        warp,
        region,
        pdf_rel_tol,
        invert_tol_eps,
        polar,
        moments,
        about_z: true,
        edge_pdf: EdgePdf::Positive,
    }
}

#[cfg(test)]
fn uniform_hemisphere_checked<F: Float>() -> Vec<Checked<F>> {
    let warp = Box::new(UniformHemisphere);
    vec![checked_direction(
        "uniform hemisphere",
        warp,
        Region::Hemisphere,
        0.0,
        4.0,
        true,
        Moments::Uniform,
    )]
}

#[cfg(test)]
fn cosine_hemisphere_checked<F: Float>() -> Vec<Checked<F>> {
    vec![Checked::Direction {
        name: "cosine hemisphere".to_string(),
        warp: Box::new(CosineHemisphere),
        region: Region::Hemisphere,
        pdf_rel_tol: 0.0,
        invert_tol_eps: 8.0,
        polar: false,
        moments: Moments::Cosine,
        about_z: true,
        edge_pdf: EdgePdf::ZeroOnAnEdgeAtZero,
    }]
}

#[cfg(test)]
fn uniform_sphere_checked<F: Float>() -> Vec<Checked<F>> {
    let warp = Box::new(UniformSphere);
    vec![checked_direction(
        "uniform sphere",
        warp,
        Region::Sphere,
        0.0,
        4.0,
        true,
        Moments::Uniform,
    )]
}

/// Cones by 1 − cos θmax through the three constructors, down to a 10⁻³ rad aperture and up
/// to the whole sphere.
#[cfg(test)]
fn cone_checked<F: Float>() -> Vec<Checked<F>> {
    let sun = 0.27f64.to_radians();
    let cones = [
        ("cone cos=0.5", UniformCone::new(F::HALF)),
        ("cone cos=0 (hemisphere)", UniformCone::new(F::ZERO)),
        ("cone cos=-1 (sphere)", UniformCone::new(-F::ONE)),
        ("cone cos=-0.9", UniformCone::new(F::from_f64(-0.9))),
        (
            "cone sun 0.27deg",
            UniformCone::from_half_angle(F::from_f64(sun)),
        ),
        (
            "cone 1e-3 rad",
            UniformCone::from_half_angle(F::from_f64(1e-3)),
        ),
        ("cone pi", UniformCone::from_half_angle(F::PI)),
        (
            "cone sin2=0.25 (30deg)",
            UniformCone::from_sin_squared_theta_max(F::from_f64(0.25)),
        ),
        (
            "cone sin2=1e-8",
            UniformCone::from_sin_squared_theta_max(F::from_f64(1e-8)),
        ),
    ];
    cones
        .into_iter()
        .map(|(name, cone)| {
            let cone = cone.unwrap_or_else(|e| panic!("{name}: {e}"));
            let region = Region::Cone(cone.one_minus_cos_theta_max().into_f64());
            checked_direction(
                name,
                Box::new(cone),
                region,
                0.0,
                8.0,
                true,
                Moments::Uniform,
            )
        })
        .collect()
}

/// The lobe exponents of the checks, from the uniform hemisphere (0) to a needle (10⁶).
#[cfg(test)]
const LOBE_EXPONENTS: [f64; 6] = [0.0, 1.0, 10.0, 1000.0, 5000.0, 1e6];

#[cfg(test)]
fn cosine_power_checked<F: Float>() -> Vec<Checked<F>> {
    LOBE_EXPONENTS
        .iter()
        .map(|&n| {
            let lobe = CosinePowerLobe::new(F::from_f64(n))
                .unwrap_or_else(|e| panic!("cosine power n={n}: {e}"));
            // exp(n·t) against exp(n·ln_1p(−(1 − cos θ))): a few ε times |n·t| ≤ ln 2^p.
            let pdf_rel_tol = 16.0
                * (1.0 + F::MANTISSA_DIGITS as f64 * core::f64::consts::LN_2)
                * F::epsilon().into_f64();
            checked_direction(
                &format!("cosine power n={n}"),
                Box::new(lobe),
                Region::Hemisphere,
                pdf_rel_tol,
                8.0,
                true,
                Moments::CosinePower(n),
            )
        })
        .collect()
}

#[cfg(test)]
fn concentric_disk_checked<F: Float>() -> Vec<Checked<F>> {
    vec![Checked::Disk {
        name: "concentric".to_string(),
        warp: Box::new(ConcentricDisk),
        polar: false,
    }]
}

#[cfg(test)]
fn polar_disk_checked<F: Float>() -> Vec<Checked<F>> {
    vec![Checked::Disk {
        name: "polar".to_string(),
        warp: Box::new(PolarDisk),
        polar: true,
    }]
}

fn uniform_hemisphere_stressed() -> Vec<Stressed> {
    vec![Stressed {
        name: "UniformHemisphere".into(),
        eval: direction(UniformHemisphere, UniformHemisphere, in_hemisphere),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 4.0,
        consistency_limit: 0.0,
        pole: true,
    }]
}

fn cosine_hemisphere_stressed() -> Vec<Stressed> {
    vec![Stressed {
        name: "CosineHemisphere".into(),
        eval: direction(CosineHemisphere, CosineHemisphere, in_hemisphere),
        zero_pdf_allowed: on_an_edge_at_zero,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_edges_and_centre,
        round_trip_bound: 8.0,
        consistency_limit: 0.0,
        pole: false,
    }]
}

fn uniform_sphere_stressed() -> Vec<Stressed> {
    vec![Stressed {
        name: "UniformSphere".into(),
        eval: direction(UniformSphere, UniformSphere, |_| true),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_poles,
        round_trip_bound: 4.0,
        consistency_limit: 0.0,
        pole: true,
    }]
}

fn cone_stressed() -> Vec<Stressed> {
    let theta = 0.3f32;
    let cone32 = UniformCone::<f32>::from_half_angle(theta).expect("valid aperture");
    let cone64 = UniformCone::<f64>::from_half_angle(f64::from(theta)).expect("valid aperture");
    vec![Stressed {
        name: format!("UniformCone(θmax = {theta})"),
        eval: direction(cone32, cone64, move |w| cone32.contains(w)),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 8.0,
        consistency_limit: 0.0,
        pole: true,
    }]
}

fn cosine_power_stressed() -> Vec<Stressed> {
    let exponent = 20.0f32;
    let lobe32 = CosinePowerLobe::<f32>::new(exponent).expect("valid exponent");
    let lobe64 = CosinePowerLobe::<f64>::new(f64::from(exponent)).expect("valid exponent");
    vec![Stressed {
        name: format!("CosinePowerLobe({exponent})"),
        eval: direction(lobe32, lobe64, in_hemisphere),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 8.0,
        consistency_limit: 64.0 * EPS * f64::from(exponent),
        pole: true,
    }]
}

fn concentric_disk_stressed() -> Vec<Stressed> {
    vec![Stressed {
        name: "ConcentricDisk".into(),
        eval: planar(ConcentricDisk, ConcentricDisk, in_disk),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_edges_and_centre,
        round_trip_bound: 4.0,
        consistency_limit: 0.0,
        pole: false,
    }]
}

fn polar_disk_stressed() -> Vec<Stressed> {
    vec![Stressed {
        name: "PolarDisk".into(),
        eval: planar(PolarDisk, PolarDisk, in_disk),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_pole,
        round_trip_bound: 4.0,
        consistency_limit: 0.0,
        pole: false,
    }]
}
