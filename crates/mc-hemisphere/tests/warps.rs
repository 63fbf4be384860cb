//! Per-warp invariants: the disks' exact points and the cosine hemisphere's zeros. The
//! invariants every warp keeps (edge inputs, a dense grid, pdf consistency, round trips, the
//! finite-difference Jacobian, normalization, moments) run on the catalogue's list of warps in
//! `xtask/src/catalogue/warp_checks.rs` (`cargo test -p xtask`), sharing `tests/common`.

mod common;

use common::*;
use mc_core::{Float, Vector2, Vector3};
use mc_hemisphere::{ConcentricDisk, CosineHemisphere, PolarDisk};

/// The concentric map's centre and corner and the polar map's centre, exactly.
fn disk_exact_points<F: Float>() {
    // Exact points: the origin and the corners.
    let half = F::HALF;
    assert_eq!(
        ConcentricDisk.sample([half, half]).to_array(),
        [F::ZERO, F::ZERO]
    );
    assert_eq!(
        ConcentricDisk.invert(F::Vec2::new(F::ZERO, F::ZERO)),
        [half, half]
    );
    assert_eq!(
        PolarDisk.sample([F::ZERO, half]).to_array(),
        [F::ZERO, F::ZERO]
    );
    let corner = ConcentricDisk.sample([F::ZERO, F::ZERO]);
    let r = corner.length().into_f64();
    assert!((r - 1.0).abs() <= 2.0 * eps::<F>(), "corner radius {r}");
    assert!(corner.x() < F::ZERO && corner.y() < F::ZERO);
    assert!((corner.x() - corner.y()).abs().into_f64() <= eps::<F>());
    let back = ConcentricDisk.invert(corner);
    assert!(
        back[0].into_f64() <= 2.0 * eps::<F>() && back[1].into_f64() <= 2.0 * eps::<F>(),
        "{back:?}"
    );
}

#[test]
fn disk_exact_points_f32() {
    disk_exact_points::<f32>();
}

#[test]
fn disk_exact_points_f64() {
    disk_exact_points::<f64>();
}

/// The cosine hemisphere's z is exactly 0 on the edges u₀ = 0 or u₁ = 0 and only there.
fn cosine_zero_only_on_the_edges<F: Float>() {
    let tiny = F::min_positive_value();
    for v in [F::ZERO, tiny, F::epsilon(), F::HALF, F::ONE_MINUS_EPSILON] {
        for (u, edge) in [
            ([F::ZERO, v], true),
            ([v, F::ZERO], true),
            ([tiny, v.max(tiny)], false),
        ] {
            let (w, pdf) = CosineHemisphere.sample_with_pdf(u);
            if edge {
                assert_eq!((w.z(), pdf), (F::ZERO, F::ZERO), "{u:?}");
            } else {
                assert!(w.z() > F::ZERO && pdf > F::ZERO, "{u:?}: z = {}", w.z());
            }
        }
    }
    // Near the rim z keeps its relative precision: u = (δ, 1/2) has r = 1 − 2δ, z = 2√(δ(1−δ)).
    let delta = F::from_f64(1e-6);
    let z = CosineHemisphere.sample([delta, F::HALF]).z().into_f64();
    let d = delta.into_f64();
    let exact = 2.0 * (d * (1.0 - d)).sqrt();
    assert!(
        (z - exact).abs() <= 4.0 * eps::<F>() * exact,
        "z = {z}, exact {exact}"
    );
}

#[test]
fn cosine_zero_only_on_the_edges_f32() {
    cosine_zero_only_on_the_edges::<f32>();
}

#[test]
fn cosine_zero_only_on_the_edges_f64() {
    cosine_zero_only_on_the_edges::<f64>();
}
