//! mc-hemisphere's warps: builders and validation cases (χ² on equal-area grids).

use crate::registry::{Built, CliFloat, Params, scalar};
use crate::suite::{Sizes, case};
use mc_hemisphere::{
    ConcentricDisk, CosineHemisphere, CosinePowerLobe, PolarDisk, UniformCone, UniformHemisphere,
    UniformSphere,
};
use mc_validate::Domain;
use mc_validate::erased::DynSampler;
use mc_validate::suite::{Case, Check};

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
