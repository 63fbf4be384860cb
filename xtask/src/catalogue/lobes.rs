//! mc-scatter's lobes: microfacet visible normals and reflection, Henyey–Greenstein and von
//! Mises–Fisher: builders and χ² cases on the sphere, and their [`Warp2D`] hooks.

use crate::catalogue::hemisphere::sharp_lobe_domain;
use crate::registry::{Built, CliFloat, Params, scalar, scalar_or};
use crate::suite::{Sizes, case};
use mc_core::Vector3;
use mc_scatter::{Beckmann, Ggx, HenyeyGreenstein, VonMisesFisher};
use mc_validate::Domain;
use mc_validate::erased::{DynSampler, Point};
use mc_validate::suite::{Case, Check};

#[cfg(test)]
use super::warps::no_checked;
#[cfg(test)]
use super::warps::{Checked, DynDirection, EdgePdf, Moments, Region};
use super::warps::{
    EPS, Stressed, Warp2D, away_from_edges, away_from_seam_and_poles, direction, in_hemisphere,
    nowhere, warp_2d,
};
use mc_core::Float;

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

// --- the 2D hooks: the generic checks' instances and the stress subjects ---------------------

/// GGX visible normals' [`Warp2D`].
pub const GGX_2D: Warp2D = warp_2d!(no_checked, ggx_stressed);
/// GGX reflection's [`Warp2D`]: stress only, as for the visible normals it reflects through.
pub const GGX_REFLECTION_2D: Warp2D = warp_2d!(no_checked, ggx_reflection_stressed);
/// Beckmann visible normals' [`Warp2D`].
pub const BECKMANN_2D: Warp2D = warp_2d!(beckmann_checked, beckmann_stressed);
/// Henyey–Greenstein's [`Warp2D`].
pub const HENYEY_GREENSTEIN_2D: Warp2D =
    warp_2d!(henyey_greenstein_checked, henyey_greenstein_stressed);
/// Von Mises–Fisher's [`Warp2D`].
pub const VON_MISES_FISHER_2D: Warp2D =
    warp_2d!(von_mises_fisher_checked, von_mises_fisher_stressed);

/// The unit vector along (x, y, z), in `F`.
fn unit<F: Float>(x: f64, y: f64, z: f64) -> F::Vec3 {
    let n = (x * x + y * y + z * z).sqrt();
    F::Vec3::new(F::from_f64(x / n), F::from_f64(y / n), F::from_f64(z / n))
}

/// A direction instance whose density is not a function of z alone (a tilted or anisotropic
/// lobe): no closed-form moments, no integral about z.
#[cfg(test)]
fn tilted<F: Float>(name: &str, warp: DynDirection<F>, region: Region, polar: bool) -> Checked<F> {
    Checked::Direction {
        name: name.to_string(),
        warp,
        region,
        // `sample_with_pdf` is `pdf(sample(u))`.
        pdf_rel_tol: 0.0,
        invert_tol_eps: 8.0,
        polar,
        moments: Moments::NoClosedForm,
        about_z: false,
        edge_pdf: EdgePdf::Positive,
    }
}

/// The validation row's anisotropic lobe; slopes from the two inverse cdfs, so no pole.
#[cfg(test)]
fn beckmann_checked<F: Float>() -> Vec<Checked<F>> {
    let normals = Beckmann::new(F::from_f64(0.2), F::from_f64(0.5))
        .and_then(|b| b.visible_normals(unit::<F>(0.6, 0.0, 0.8)))
        .unwrap_or_else(|e| panic!("beckmann: {e}"));
    vec![tilted(
        "beckmann α 0.2,0.5 wo 0.6,0,0.8",
        Box::new(normals),
        Region::Hemisphere,
        false,
    )]
}

/// The validation rows' g, with E[cos θ] = g and E[cos² θ] = (1 + 2g²)/3 (the Legendre
/// moments E[P_l(cos θ)] = gˡ).
#[cfg(test)]
fn henyey_greenstein_checked<F: Float>() -> Vec<Checked<F>> {
    [0.7f64, -0.5, 0.0]
        .iter()
        .map(|&g| {
            let phase = HenyeyGreenstein::new(F::from_f64(g))
                .unwrap_or_else(|e| panic!("henyey-greenstein g={g}: {e}"));
            Checked::Direction {
                name: format!("henyey-greenstein g={g}"),
                warp: Box::new(phase),
                region: Region::Sphere,
                pdf_rel_tol: 8.0 * F::epsilon().into_f64(),
                invert_tol_eps: 8.0,
                polar: true,
                moments: Moments::Closed {
                    z: g,
                    z_squared: (1.0 + 2.0 * g * g) / 3.0,
                },
                about_z: true,
                edge_pdf: EdgePdf::Positive,
            }
        })
        .collect()
}

/// The validation rows' κ, with E[cos θ] = coth κ − 1/κ and E[cos² θ] = 1 − 2E[cos θ]/κ.
#[cfg(test)]
fn von_mises_fisher_checked<F: Float>() -> Vec<Checked<F>> {
    [0.5f64, 50.0]
        .iter()
        .map(|&kappa| {
            let lobe = VonMisesFisher::new(F::from_f64(kappa))
                .unwrap_or_else(|e| panic!("von-mises-fisher κ={kappa}: {e}"));
            let mean = 1.0 / kappa.tanh() - 1.0 / kappa;
            Checked::Direction {
                name: format!("von-mises-fisher κ={kappa}"),
                warp: Box::new(lobe),
                region: Region::Sphere,
                // e^{−κ(1 − cos θ)} from 1 − cos θ rounded by a few ε (absolutely, up to 2):
                // relative error a few ε times 1 + 2κ.
                pdf_rel_tol: 8.0 * (1.0 + 2.0 * kappa) * F::epsilon().into_f64(),
                invert_tol_eps: 8.0,
                polar: true,
                moments: Moments::Closed {
                    z: mean,
                    z_squared: 1.0 - 2.0 * mean / kappa,
                },
                about_z: true,
                edge_pdf: EdgePdf::Positive,
            }
        })
        .collect()
}

fn ggx_stressed() -> Vec<Stressed> {
    let n32 = Ggx::<f32>::isotropic(0.3)
        .and_then(|g| g.visible_normals(unit::<f32>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    let n64 = Ggx::<f64>::isotropic(0.3)
        .and_then(|g| g.visible_normals(unit::<f64>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    vec![Stressed {
        name: "GgxVisibleNormals(α = 0.3, ωo = (0.6, 0, 0.8))".into(),
        eval: direction(n32, n64, in_hemisphere),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_edges,
        // No bound stated; the error grows toward u₀ → 1 (measured only).
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    }]
}

fn ggx_reflection_stressed() -> Vec<Stressed> {
    let r32 = Ggx::<f32>::isotropic(0.3)
        .and_then(|g| g.reflection(unit::<f32>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    let r64 = Ggx::<f64>::isotropic(0.3)
        .and_then(|g| g.reflection(unit::<f64>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    vec![Stressed {
        name: "MicrofacetReflection<GgxVisibleNormals>(α = 0.3, ωo = (0.6, 0, 0.8))".into(),
        // Reflected directions cover the whole sphere (those below the surface count in the
        // density).
        eval: direction(r32, r64, |_| true),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_edges,
        // The visible normals' round trip, which grows toward u₀ → 1 (measured only).
        round_trip_bound: f64::INFINITY,
        consistency_limit: 0.0,
        pole: false,
    }]
}

fn beckmann_stressed() -> Vec<Stressed> {
    let n32 = Beckmann::<f32>::new(0.2, 0.5)
        .and_then(|b| b.visible_normals(unit::<f32>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    let n64 = Beckmann::<f64>::new(0.2, 0.5)
        .and_then(|b| b.visible_normals(unit::<f64>(0.6, 0.0, 0.8)))
        .expect("valid roughness and direction");
    vec![Stressed {
        name: "BeckmannVisibleNormals(α = (0.2, 0.5), ωo = (0.6, 0, 0.8))".into(),
        eval: direction(n32, n64, in_hemisphere),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_edges,
        round_trip_bound: 8.0,
        consistency_limit: 0.0,
        pole: false,
    }]
}

fn henyey_greenstein_stressed() -> Vec<Stressed> {
    let g = 0.7f32;
    let p32 = HenyeyGreenstein::<f32>::new(g).expect("valid g");
    let p64 = HenyeyGreenstein::<f64>::new(f64::from(g)).expect("valid g");
    vec![Stressed {
        name: format!("HenyeyGreenstein(g = {g})"),
        eval: direction(p32, p64, |_| true),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_poles,
        round_trip_bound: 8.0,
        consistency_limit: 8.0 * EPS,
        pole: true,
    }]
}

fn von_mises_fisher_stressed() -> Vec<Stressed> {
    let kappa = 50.0f32;
    let l32 = VonMisesFisher::<f32>::new(kappa).expect("valid κ");
    let l64 = VonMisesFisher::<f64>::new(f64::from(kappa)).expect("valid κ");
    vec![Stressed {
        name: format!("VonMisesFisher(κ = {kappa})"),
        eval: direction(l32, l64, |_| true),
        zero_pdf_allowed: nowhere,
        infinite_pdf_allowed: nowhere,
        round_trip_region: away_from_seam_and_poles,
        round_trip_bound: 8.0,
        consistency_limit: 8.0 * (1.0 + 2.0 * f64::from(kappa)) * EPS,
        pole: true,
    }]
}
