//! mc-scatter's lobes: microfacet visible normals and reflection, Henyey–Greenstein and von
//! Mises–Fisher: builders and χ² cases on the sphere.

use crate::catalogue::hemisphere::sharp_lobe_domain;
use crate::registry::{Built, CliFloat, Params, scalar, scalar_or};
use crate::suite::{Sizes, case};
use mc_core::Vector3;
use mc_scatter::{Beckmann, Ggx, HenyeyGreenstein, VonMisesFisher};
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};

/// The incident direction `--wo x,y,z` (normalized here), +z if absent.
fn incident<F: CliFloat>(p: &Params) -> Result<F::Vec3, String> {
    if !p.contains_key("wo") {
        return Ok(F::Vec3::new(F::ZERO, F::ZERO, F::ONE));
    }
    let v = crate::catalogue::geometry::vector::<F>(p, "wo")?;
    Ok(v * (F::ONE / v.length()))
}

fn roughness<F: CliFloat>(p: &Params) -> Result<(F, F), String> {
    let alpha_x = scalar::<F>(p, "alpha-x")?;
    Ok((alpha_x, scalar_or(p, "alpha-y", alpha_x)?))
}

pub fn ggx<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let ((alpha_x, alpha_y), wo) = (roughness::<F>(p)?, incident::<F>(p)?);
    let normals = Ggx::new(alpha_x, alpha_y)
        .and_then(|g| g.visible_normals(wo))
        .map_err(|e| format!("ggx: {e}"))?;
    Ok(Built::of(DynSampler::direction(normals)))
}

const GGX_ROWS: [&[(&str, &str)]; 3] = [
    &[("alpha-x", "0.3"), ("wo", "0.6,0,0.8")],
    &[
        ("alpha-x", "0.15"),
        ("alpha-y", "0.6"),
        ("wo", "0.8660254037844386,0,0.5"),
    ],
    &[("alpha-x", "1"), ("wo", "1,0,1e-8")],
];

pub fn ggx_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    GGX_ROWS
        .iter()
        .map(|pairs| {
            let (mut c, _) = case::<F>("ggx", pairs);
            c.checks
                .push((Check::Grid(Domain::hemisphere(16, 32)), s.chi2));
            c
        })
        .collect()
}

pub fn ggx_reflection<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let ((alpha_x, alpha_y), wo) = (roughness::<F>(p)?, incident::<F>(p)?);
    let reflection = Ggx::new(alpha_x, alpha_y)
        .and_then(|g| g.visible_normals(wo))
        .map_err(|e| format!("ggx-reflection: {e}"))?
        .reflection();
    Ok(Built::of(DynSampler::direction(reflection)))
}

pub fn ggx_reflection_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>("ggx-reflection", &[("alpha-x", "0.3"), ("wo", "0.6,0,0.8")]);
    c.checks.push((Check::Grid(Domain::sphere(16, 32)), s.chi2));
    vec![c]
}

pub fn beckmann<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let ((alpha_x, alpha_y), wo) = (roughness::<F>(p)?, incident::<F>(p)?);
    let normals = Beckmann::new(alpha_x, alpha_y)
        .and_then(|b| b.visible_normals(wo))
        .map_err(|e| format!("beckmann: {e}"))?;
    Ok(Built::of(DynSampler::direction(normals)))
}

pub fn beckmann_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut c, _) = case::<F>(
        "beckmann",
        &[("alpha-x", "0.2"), ("alpha-y", "0.5"), ("wo", "0.6,0,0.8")],
    );
    // Beckmann's sampler runs Newton steps on erfc (about 1.4 µs a sample): a tenth of the count.
    c.checks
        .push((Check::Grid(Domain::hemisphere(12, 24)), s.chi2 / 10));
    vec![c]
}

pub fn henyey_greenstein<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let phase = HenyeyGreenstein::new(scalar::<F>(p, "g")?)
        .map_err(|e| format!("henyey-greenstein: {e}"))?;
    Ok(Built::of(DynSampler::direction(phase)))
}

pub fn henyey_greenstein_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    ["0.7", "-0.5", "0"]
        .iter()
        .map(|&g| {
            let (mut c, _) = case::<F>("henyey-greenstein", &[("g", g)]);
            c.checks.push((Check::Grid(Domain::sphere(24, 16)), s.chi2));
            c
        })
        .collect()
}

pub fn von_mises_fisher<F: CliFloat>(p: &Params, _: u64) -> Result<Built<F>, String> {
    let lobe = VonMisesFisher::new(scalar::<F>(p, "kappa")?)
        .map_err(|e| format!("von-mises-fisher: {e}"))?;
    Ok(Built::of(DynSampler::direction(lobe)))
}

pub fn von_mises_fisher_cases<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let (mut broad, _) = case::<F>("von-mises-fisher", &[("kappa", "0.5")]);
    broad
        .checks
        .push((Check::Grid(Domain::sphere(16, 16)), s.chi2));
    let (mut sharp, _) = case::<F>("von-mises-fisher", &[("kappa", "50")]);
    sharp
        .checks
        .push((Check::Grid(sharp_lobe_domain(16)), s.chi2));
    vec![broad, sharp]
}

/// A mutant: GGX visible normals drawn at α = 0.3 but judged by the density at α = 0.33.
pub fn mutants<F: CliFloat>(s: Sizes) -> Vec<Case<F>> {
    let wo = F::Vec3::new(F::from_f64(0.6), F::ZERO, F::from_f64(0.8));
    let drawn = Ggx::isotropic(F::from_f64(0.3)).and_then(|g| g.visible_normals(wo));
    let claimed = Ggx::isotropic(F::from_f64(0.33)).and_then(|g| g.visible_normals(wo));
    let (Ok(drawn), Ok(claimed)) = (drawn, claimed) else {
        unreachable!("valid roughness and direction")
    };
    let sampler = DynSampler::new(
        2,
        move |u: &[F]| {
            let m = drawn.sample([u[0], u[1]]);
            Point::Direction(m.x(), m.y(), m.z())
        },
        move |x| match x {
            Point::Direction(a, b, c) => claimed.pdf(F::Vec3::new(a, b, c)),
            _ => F::ZERO,
        },
    );
    vec![
        Case::new("mutant: ggx α 0.3 judged at 0.33", sampler)
            .params("wo=0.6,0,0.8")
            .check(Check::Grid(Domain::hemisphere(16, 32)), s.chi2)
            .mutant(),
    ]
}
