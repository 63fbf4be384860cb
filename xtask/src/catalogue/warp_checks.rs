//! The invariants every 2D warp keeps, run on the catalogue's one list of them (each entry's
//! [`Warp2D`] checked instances: the hemispheres, the sphere, cones through every constructor,
//! cosine-power lobes from n = 0 to 10⁶, mc-scatter's lobes, spherical polygons, the
//! equal-area and lat-long maps, the disks), in f32 and f64: edge inputs, a dense grid
//! and pseudo-random inputs (finite, unit length, inside the domain, pdf consistent with
//! `sample_with_pdf`, the stated round trip away from the seams), the finite-difference Jacobian
//! against the pdf (f64), the pdf integrating to 1, the first moments against closed forms, and
//! the contract of mc-hemisphere's property tests. The helpers are mc-hemisphere's
//! `tests/common` (shared with that crate's per-warp tests, which stay there).

#[path = "../../../crates/mc-hemisphere/tests/common/mod.rs"]
mod common;

use super::warps::{Checked, DynDirection, EdgePdf, Moments, Region};
use super::{Warp2D, warps_2d};
use common::{
    Domain, Hash, contract, cross, edge_inputs, eps, grid, in_domain, integrate_radial, norm,
    to_f64,
};
use mc_core::{Float, Vector2, Vector3};

/// f32 or f64: picks the entry's checked instances in this precision.
trait Precision: Float {
    fn checked(warp: &Warp2D) -> Vec<Checked<Self>>;
}

impl Precision for f32 {
    fn checked(warp: &Warp2D) -> Vec<Checked<f32>> {
        (warp.checked_f32)()
    }
}

impl Precision for f64 {
    fn checked(warp: &Warp2D) -> Vec<Checked<f64>> {
        (warp.checked_f64)()
    }
}

/// A checked direction warp, as the checks read it.
struct DirectionWarp<F: Float> {
    name: String,
    warp: DynDirection<F>,
    domain: Domain,
    /// Relative tolerance of pdf(sample(u)) against sample_with_pdf(u).1.
    pdf_rel_tol: f64,
    /// Bound on |invert(sample(u)) − u| in units of ε, away from the seams.
    invert_tol_eps: f64,
    /// Whether the pole is at u₀ = 0 (polar-type map; u₁ is meaningless there).
    polar: bool,
    moments: Moments,
    /// Whether the density depends on z alone.
    about_z: bool,
    edge_pdf: EdgePdf,
}

/// A checked disk warp.
struct Disk<F: Float> {
    name: String,
    warp: super::warps::DynDisk<F>,
    polar: bool,
}

/// Every checked direction warp of the catalogue, in catalogue order.
fn direction_warps<F: Precision>() -> Vec<DirectionWarp<F>> {
    warps_2d()
        .flat_map(|(_, w)| F::checked(w))
        .filter_map(|c| match c {
            Checked::Direction {
                name,
                warp,
                region,
                pdf_rel_tol,
                invert_tol_eps,
                polar,
                moments,
                about_z,
                edge_pdf,
            } => Some(DirectionWarp {
                name,
                warp,
                domain: match region {
                    Region::Hemisphere => Domain::Hemisphere,
                    Region::Sphere => Domain::Sphere,
                    Region::Cone(d) => Domain::Cone(d),
                },
                pdf_rel_tol,
                invert_tol_eps,
                polar,
                moments,
                about_z,
                edge_pdf,
            }),
            Checked::Disk { .. } => None,
        })
        .collect()
}

/// Every checked disk warp of the catalogue, in catalogue order.
fn disks<F: Precision>() -> Vec<Disk<F>> {
    warps_2d()
        .flat_map(|(_, w)| F::checked(w))
        .filter_map(|c| match c {
            Checked::Disk { name, warp, polar } => Some(Disk { name, warp, polar }),
            Checked::Direction { .. } => None,
        })
        .collect()
}

/// The checks cover what the catalogue lists: 3 hemispheres and spheres, 9 cones, 6
/// cosine-power lobes, Beckmann visible normals, 3 Henyey–Greenstein and 2 von Mises–Fisher
/// lobes, a spherical triangle and 2 rectangles, the equal-area and lat-long maps (29
/// directions), and the 2 disks, in both precisions alike.
#[test]
fn every_warp_is_checked() {
    let names = |v: Vec<DirectionWarp<f32>>| v.into_iter().map(|w| w.name).collect::<Vec<_>>();
    let single = names(direction_warps::<f32>());
    let double: Vec<String> = direction_warps::<f64>()
        .into_iter()
        .map(|w| w.name)
        .collect();
    assert_eq!(single, double);
    assert_eq!(single.len(), 29, "{single:?}");
    let disk_names: Vec<String> = disks::<f64>().into_iter().map(|d| d.name).collect();
    assert_eq!(disk_names, ["concentric", "polar"]);
    assert_eq!(disks::<f32>().len(), 2);
}

/// Checks one direction warp at one u; returns (length error in ε, inversion error in ε or 0).
fn check_direction<F: Float>(w: &DirectionWarp<F>, u: [F; 2]) -> (f64, f64) {
    let x = w.warp.sample(u);
    let (x2, p) = w.warp.sample_with_pdf(u);
    let c = to_f64::<F>(x);
    assert!(
        c.iter().all(|v| v.is_finite()),
        "{}: non-finite {c:?} at {u:?}",
        w.name
    );
    assert_eq!(
        x, x2,
        "{}: sample and sample_with_pdf differ at {u:?}",
        w.name
    );
    let len_err = (norm(c) - 1.0).abs() / eps::<F>();
    assert!(
        len_err <= 3.0,
        "{} ({}): |ω| − 1 = {len_err} ε at {u:?}",
        w.name,
        F::NAME
    );
    assert!(
        in_domain::<F>(w.domain, x),
        "{}: {c:?} outside the domain at {u:?}",
        w.name
    );
    if w.domain == Domain::Hemisphere {
        assert!(x.z() >= F::ZERO, "{}: z < 0 at {u:?}", w.name);
    }
    // pdf(sample(u)) agrees with the reported value.
    let q = w.warp.pdf(x);
    let rel = (q.into_f64() - p.into_f64()).abs() / p.into_f64().max(f64::MIN_POSITIVE);
    // +∞ only where documented: the lat-long map's pole, u₁ = 0 or subnormal.
    let infinite_allowed =
        w.edge_pdf == EdgePdf::InfiniteAtThePole && u[1] < F::min_positive_value();
    assert!(
        p >= F::ZERO && (p.is_finite() || infinite_allowed),
        "{}: bad pdf {p} at {u:?}",
        w.name
    );
    assert!(
        rel <= w.pdf_rel_tol || q == p,
        "{}: pdf {q} vs reported {p} at {u:?}",
        w.name
    );
    // Zero densities only where documented: the cosine hemisphere's edges u₀ = 0 or u₁ = 0.
    if p == F::ZERO {
        assert!(
            w.edge_pdf == EdgePdf::ZeroOnAnEdgeAtZero && (u[0] == F::ZERO || u[1] == F::ZERO),
            "{}: zero pdf at {u:?}",
            w.name
        );
    }
    // The inverse, away from the seams: φ's seam u₁ ≈ 0 or 1, and the pole for polar maps.
    let seam = 1e-3;
    let (a, b) = (u[0].into_f64(), u[1].into_f64());
    let near_seam = if w.polar {
        b < seam || b > 1.0 - seam || a < seam
    } else {
        a < seam || b < seam || a > 1.0 - seam || b > 1.0 - seam
    };
    let mut inv_err = 0.0;
    if !near_seam {
        let v = w.warp.invert(x);
        let e = ((v[0].into_f64() - a).abs()).max((v[1].into_f64() - b).abs()) / eps::<F>();
        assert!(
            e <= w.invert_tol_eps,
            "{} ({}): invert error {e} ε at {u:?} -> {v:?}",
            w.name,
            F::NAME
        );
        inv_err = e;
    }
    (len_err, inv_err)
}

fn directions_on_edges_and_grid<F: Precision>() {
    let n = if cfg!(debug_assertions) { 64 } else { 400 };
    let mut inputs = edge_inputs::<F>();
    inputs.extend(grid::<F>(n));
    let mut h = Hash(7);
    inputs.extend((0..4000).map(|_| h.uniform2::<F>()));
    for w in direction_warps::<F>() {
        let (mut len, mut inv) = (0.0f64, 0.0f64);
        for &u in &inputs {
            let (l, i) = check_direction(&w, u);
            len = len.max(l);
            inv = inv.max(i);
        }
        println!(
            "{:>4} {:<28} max | |w|-1 | = {len:.2} eps, max invert error = {inv:.2} eps",
            F::NAME,
            w.name
        );
    }
}

#[test]
fn directions_f32() {
    directions_on_edges_and_grid::<f32>();
}

#[test]
fn directions_f64() {
    directions_on_edges_and_grid::<f64>();
}

fn disks_on_edges_and_grid<F: Precision>() {
    let n = if cfg!(debug_assertions) { 64 } else { 400 };
    let mut inputs = edge_inputs::<F>();
    inputs.extend(grid::<F>(n));
    for Disk { name, warp, polar } in disks::<F>() {
        let mut inv = 0.0f64;
        for &u in &inputs {
            let p = warp.sample(u);
            let (p2, pdf) = warp.sample_with_pdf(u);
            assert_eq!(p, p2);
            let r2 = p.x().into_f64().powi(2) + p.y().into_f64().powi(2);
            assert!(
                r2.is_finite() && r2 <= 1.0 + 4.0 * eps::<F>(),
                "{name}: r² = {r2} at {u:?}"
            );
            assert_eq!(pdf, F::INV_PI);
            assert_eq!(warp.pdf(p), F::INV_PI, "{name}: pdf at {u:?}");
            let (a, b) = (u[0].into_f64(), u[1].into_f64());
            let near_seam = polar && (a < 1e-3 || !(1e-3..=1.0 - 1e-3).contains(&b));
            if !near_seam {
                let v = warp.invert(p);
                let e = ((v[0].into_f64() - a).abs()).max((v[1].into_f64() - b).abs()) / eps::<F>();
                assert!(
                    e <= 8.0,
                    "{name} ({}): invert error {e} ε at {u:?}",
                    F::NAME
                );
                inv = inv.max(e);
            }
        }
        println!("{:>4} {name:<12} max invert error = {inv:.2} eps", F::NAME);
        // Outside the disk the density is 0.
        assert_eq!(
            warp.pdf(F::Vec2::new(F::from_f64(0.8), F::from_f64(0.61))),
            F::ZERO
        );
    }
}

#[test]
fn disks_f32() {
    disks_on_edges_and_grid::<f32>();
}

#[test]
fn disks_f64() {
    disks_on_edges_and_grid::<f64>();
}

/// |∂ω/∂u₀ × ∂ω/∂u₁|⁻¹ = pdf on a grid, by central differences in f64. The grid's u₁ offset
/// keeps it off the concentric map's diagonals |a| = |b|.
#[test]
fn jacobian_matches_pdf_for_every_direction_warp() {
    let (n, h) = (24usize, 1e-6);
    for w in direction_warps::<f64>() {
        let mut worst = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                let u = [(i as f64 + 0.5) / n as f64, (j as f64 + 0.25) / n as f64];
                let at = |a: f64, b: f64| {
                    let v = w.warp.sample([a, b]);
                    [v.x, v.y, v.z]
                };
                let d0: Vec<f64> = (0..3)
                    .map(|k| (at(u[0] + h, u[1])[k] - at(u[0] - h, u[1])[k]) / (2.0 * h))
                    .collect();
                let d1: Vec<f64> = (0..3)
                    .map(|k| (at(u[0], u[1] + h)[k] - at(u[0], u[1] - h)[k]) / (2.0 * h))
                    .collect();
                let area = norm(cross([d0[0], d0[1], d0[2]], [d1[0], d1[1], d1[2]]));
                let pdf = w.warp.pdf(w.warp.sample(u));
                let rel = (1.0 / area - pdf).abs() / pdf;
                assert!(
                    rel <= 1e-7,
                    "{}: 1/|J| = {} but pdf = {pdf} at {u:?}",
                    w.name,
                    1.0 / area
                );
                worst = worst.max(rel);
            }
        }
        println!("{:<28} max relative |1/|J| - pdf| = {worst:.2e}", w.name);
    }
}

#[test]
fn jacobian_matches_pdf_for_the_disks() {
    let (n, h) = (32usize, 1e-6);
    for Disk { name, warp, .. } in disks::<f64>() {
        let mut worst = 0.0f64;
        for i in 0..n {
            for j in 0..n {
                let u = [(i as f64 + 0.5) / n as f64, (j as f64 + 0.25) / n as f64];
                let d0 =
                    (warp.sample([u[0] + h, u[1]]) - warp.sample([u[0] - h, u[1]])) * (0.5 / h);
                let d1 =
                    (warp.sample([u[0], u[1] + h]) - warp.sample([u[0], u[1] - h])) * (0.5 / h);
                let det = (d0.x * d1.y - d0.y * d1.x).abs();
                let pdf = warp.pdf(warp.sample(u));
                let rel = (1.0 / det - pdf).abs() / pdf;
                assert!(
                    rel <= 1e-8,
                    "{name}: 1/|det| = {} but pdf = {pdf} at {u:?}",
                    1.0 / det
                );
                worst = worst.max(rel);
            }
        }
        println!("{name:<12} max relative |1/|det| - pdf| = {worst:.2e}");
    }
}

/// ∫ pdf dω over the whole sphere = 1, in (1 − cos θ, φ) coordinates (dω = d(1−cos θ) dφ),
/// split at the domain's edge, for the warps whose density depends on z alone. Directions are
/// rounded to F, so this also checks pdf's support test in F. On the sphere each half is
/// integrated from its own pole (the south in 1 + cos θ), on panels shrinking geometrically
/// down to 10⁻³⁰ there, so that a density singular at the poles (the lat-long map's
/// 1/sin θ, integrable) is resolved.
fn pdfs_integrate_to_one<F: Precision>(tol: f64) {
    let phis = [0.3f64, 2.0, 4.5];
    // The pdf at distance t from the north (z = 1 − t) or the south (z = t − 1) pole.
    let at = |w: &DirectionWarp<F>, t: f64, north: bool, phi: f64| {
        let sin = (t * (2.0 - t)).sqrt();
        let cos = if north { 1.0 - t } else { t - 1.0 };
        let dir = mc_hemisphere::spherical_direction(
            F::from_f64(sin),
            F::from_f64(cos),
            F::from_f64(phi),
        );
        w.warp.pdf(dir).into_f64()
    };
    for w in direction_warps::<F>().into_iter().filter(|w| w.about_z) {
        let mut integral = 0.0;
        for &phi in &phis {
            integral += match w.domain {
                Domain::Sphere => {
                    let tiny: Vec<f64> = (160..=300).map(|k| 10f64.powf(-0.1 * k as f64)).collect();
                    integrate_radial(1.0, &tiny, 2, &mut |t| at(&w, t, true, phi))
                        + integrate_radial(1.0, &tiny, 2, &mut |t| at(&w, t, false, phi))
                }
                Domain::Hemisphere => {
                    integrate_radial(2.0, &[1.0], 2, &mut |s| at(&w, s, true, phi))
                }
                Domain::Cone(d) => integrate_radial(2.0, &[d], 2, &mut |s| at(&w, s, true, phi)),
            } * core::f64::consts::TAU;
        }
        integral /= phis.len() as f64;
        println!(
            "{:>4} {:<28} integral of pdf - 1 = {:.2e}",
            F::NAME,
            w.name,
            integral - 1.0
        );
        assert!(
            (integral - 1.0).abs() <= tol,
            "{} ({}): ∫pdf = {integral}",
            w.name,
            F::NAME
        );
    }
    for Disk { name, warp, .. } in disks::<F>() {
        let mut integral = 0.0;
        for &phi in &phis {
            integral += integrate_radial(1.5, &[1.0], 2, &mut |r| {
                let p = F::Vec2::new(F::from_f64(r * phi.cos()), F::from_f64(r * phi.sin()));
                warp.pdf(p).into_f64() * r
            }) * core::f64::consts::TAU;
        }
        integral /= phis.len() as f64;
        assert!(
            (integral - 1.0).abs() <= tol,
            "{name} ({}): ∫pdf = {integral}",
            F::NAME
        );
    }
}

#[test]
fn pdfs_integrate_to_one_f32() {
    pdfs_integrate_to_one::<f32>(4e-7);
}

#[test]
fn pdfs_integrate_to_one_f64() {
    pdfs_integrate_to_one::<f64>(1e-11);
}

/// Moments over a stratified (midpoint) grid of u against closed forms: catches maps that cover
/// their domain twice or flip it, which a local Jacobian check cannot see. The warps with no
/// closed form are left out.
#[test]
fn moments_match_closed_forms() {
    let n = 256usize;
    for w in direction_warps::<f64>()
        .into_iter()
        .filter(|w| w.moments != Moments::NoClosedForm)
    {
        let (mut mean_z, mut mean_z2, mut mean_x, mut mean_y) = (0.0, 0.0, 0.0, 0.0);
        for i in 0..n {
            for j in 0..n {
                let u = [(i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64];
                let v = w.warp.sample(u);
                mean_z += v.z;
                mean_z2 += v.z * v.z;
                mean_x += v.x;
                mean_y += v.y;
            }
        }
        let count = (n * n) as f64;
        let (mean_z, mean_z2) = (mean_z / count, mean_z2 / count);
        // E[z] and E[z²] under each density.
        let (ez, ez2) = match (w.domain, w.moments) {
            (_, Moments::Closed { z, z_squared }) => (z, z_squared),
            (_, Moments::NoClosedForm) => unreachable!("filtered out above"),
            (_, Moments::CosinePower(k)) => ((k + 1.0) / (k + 2.0), (k + 1.0) / (k + 3.0)),
            (_, Moments::Cosine) => (2.0 / 3.0, 0.5),
            (Domain::Hemisphere, Moments::Uniform) => (0.5, 1.0 / 3.0),
            (Domain::Sphere, Moments::Uniform) => (0.0, 1.0 / 3.0),
            (Domain::Cone(d), Moments::Uniform) => {
                // 1 − z uniform on [0, d].
                (1.0 - d / 2.0, 1.0 - d + d * d / 3.0)
            }
        };
        // Midpoint-rule error: O(N⁻²) for smooth maps, O(N⁻³ᐟ²) for the cosine map's √ at the rim.
        let tol = 5e-4;
        assert!(
            (mean_z - ez).abs() <= tol,
            "{}: E[z] = {mean_z}, expected {ez}",
            w.name
        );
        assert!(
            (mean_z2 - ez2).abs() <= tol,
            "{}: E[z²] = {mean_z2}, expected {ez2}",
            w.name
        );
        assert!(
            !w.about_z || ((mean_x / count).abs() <= tol && (mean_y / count).abs() <= tol),
            "{}: E[x] = {}, E[y] = {}",
            w.name,
            mean_x / count,
            mean_y / count
        );
    }
    // Disks: E[r²] = 1/2, E[x] = E[y] = 0.
    for Disk { name, warp, .. } in disks::<f64>() {
        let (mut r2, mut x) = (0.0, 0.0);
        for i in 0..n {
            for j in 0..n {
                let p = warp.sample([(i as f64 + 0.5) / n as f64, (j as f64 + 0.5) / n as f64]);
                r2 += p.length_squared();
                x += p.x + p.y;
            }
        }
        let count = (n * n) as f64;
        assert!(
            (r2 / count - 0.5).abs() <= 1e-4,
            "{name}: E[r²] = {}",
            r2 / count
        );
        assert!((x / count).abs() <= 1e-4, "{name}");
    }
}

/// The contract of mc-hemisphere's property tests (`tests/properties.rs`, which keeps it for
/// random apertures and exponents) on every checked direction warp, at 512 pseudo-random
/// inputs from a fixed seed, in f32 and f64.
#[test]
fn fixed_warps_keep_the_contract() {
    let (singles, doubles) = (direction_warps::<f32>(), direction_warps::<f64>());
    let mut h = Hash(0x0051_7e57);
    for _ in 0..512 {
        let (u0, u1) = (h.next_u64(), h.next_u64());
        for w in &singles {
            let u = [f32::from_canonical_u64(u0), f32::from_canonical_u64(u1)];
            contract(&*w.warp, w.domain, u, w.pdf_rel_tol, w.polar)
                .unwrap_or_else(|e| panic!("{} (f32) at {u:?}: {e}", w.name));
        }
        for w in &doubles {
            let u = [f64::from_canonical_u64(u0), f64::from_canonical_u64(u1)];
            contract(&*w.warp, w.domain, u, w.pdf_rel_tol, w.polar)
                .unwrap_or_else(|e| panic!("{} (f64) at {u:?}: {e}", w.name));
        }
    }
}
