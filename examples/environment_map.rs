//! Irradiance from a lat-long environment map, E = ∫_H L(ω) cos θ dω, three ways.
//!
//! The map (256 × 128 pixels, z up, row 0 at the zenith) is generated in code: a sky gradient
//! from 1.0 at the zenith to 0.3 at the horizon, a dim ground (0.1), and a small sun of
//! radiance 20 000 and angular radius 2° at 35° from the zenith. The surface point faces up
//! (normal +z). Three estimators, at the same number of directions per estimate:
//! 1. cosine-weighted hemisphere sampling (what a Lambertian BSDF draws);
//! 2. environment-map sampling ([`EnvironmentLight`]: a table over the pixels weighted by
//!    radiance · sin θ, its density converted to solid angle by 1/(2π² sin θ));
//! 3. MIS of the two: one direction from each per term (power and balance heuristics), and
//!    one-sample MIS choosing the map with probability 0.9 and the cosine lobe with 0.1.
//!
//! The exact value is the sum over the pixels: the map is piecewise constant, and a pixel
//! [φ₀, φ₁] × [θ₀, θ₁] (clipped to θ ≤ π/2) contributes L·Δφ·(sin²θ₁ − sin²θ₀)/2. Each RMSE is
//! measured over independent runs against it.
//!
//! Run: `cargo run --release --example environment_map` (`-- --quick` for fewer runs).

use std::f64::consts::PI;

use glam::DVec3;
use montecarlo::Pcg32;
use montecarlo::estimate::{
    DirectLighting, EnvironmentLight, Estimator, Light, LightingStrategy, MisHeuristic,
    OneSampleMis, SamplingStrategy,
};
use montecarlo::hemisphere::LatLong;

const WIDTH: usize = 256;
const HEIGHT: usize = 128;
const SUN_RADIANCE: f64 = 20_000.0;
const SUN_ANGULAR_RADIUS_DEGREES: f64 = 2.0;

/// The direction of (θ, φ) with z up.
fn direction(theta: f64, phi: f64) -> DVec3 {
    DVec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// The sky, ground and sun, sampled at each pixel's centre.
fn build_map() -> Vec<f64> {
    let sun = direction(35f64.to_radians(), 0.8);
    let cos_sun = SUN_ANGULAR_RADIUS_DEGREES.to_radians().cos();
    let mut image = Vec::with_capacity(WIDTH * HEIGHT);
    for row in 0..HEIGHT {
        let theta = PI * (row as f64 + 0.5) / HEIGHT as f64;
        for column in 0..WIDTH {
            let phi = 2.0 * PI * (column as f64 + 0.5) / WIDTH as f64;
            let w = direction(theta, phi);
            let sky = if theta < PI / 2.0 {
                0.3 + 0.7 * theta.cos()
            } else {
                0.1
            };
            image.push(if w.dot(sun) >= cos_sun {
                SUN_RADIANCE
            } else {
                sky
            });
        }
    }
    image
}

/// Σ over the pixels of L·∫ cos θ dω, each pixel's integral Δφ·(sin²θ₁ − sin²θ₀)/2 over its
/// part above the horizon.
fn exact_irradiance(image: &[f64]) -> f64 {
    let delta_phi = 2.0 * PI / WIDTH as f64;
    let mut total = 0.0;
    for row in 0..HEIGHT {
        let theta0 = PI * row as f64 / HEIGHT as f64;
        if theta0 >= PI / 2.0 {
            break;
        }
        let theta1 = (PI * (row + 1) as f64 / HEIGHT as f64).min(PI / 2.0);
        let weight = delta_phi * 0.5 * (theta1.sin().powi(2) - theta0.sin().powi(2));
        total += weight * image[row * WIDTH..(row + 1) * WIDTH].iter().sum::<f64>();
    }
    total
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let runs: u64 = if quick { 100 } else { 1000 };
    let image = build_map();
    let exact = exact_irradiance(&image);
    let light = EnvironmentLight::new(&image, WIDTH, HEIGHT, LatLong::z_up())
        .expect("the map is finite, non-negative and not black");
    let radiance = |w: DVec3| light.radiance(w);
    let sun_share = {
        let sky_only: Vec<f64> = image
            .iter()
            .map(|&l| if l == SUN_RADIANCE { 0.0 } else { l })
            .collect();
        1.0 - exact_irradiance(&sky_only) / exact
    };
    println!(
        "{WIDTH}×{HEIGHT} lat-long map, sun {SUN_RADIANCE} at 35° (radius {SUN_ANGULAR_RADIUS_DEGREES}°): exact E = {exact:.6} (the sun {:.1}%)",
        100.0 * sun_share
    );
    println!(
        "RMSE over {runs} runs (relative RMSE in brackets); MIS uses one direction of each kind per term"
    );
    println!(
        "{:>10}  {:>22}  {:>22}  {:>22}  {:>22}  {:>22}",
        "directions",
        "cosine",
        "environment map",
        "MIS (power)",
        "MIS (balance)",
        "one-sample 0.9/0.1"
    );
    let mixture = [
        (SamplingStrategy::Light(&light), 0.9),
        (SamplingStrategy::CosineHemisphere, 0.1),
    ];
    for directions in [16u64, 64, 256, 1024] {
        let mut squared = [0.0f64; 5];
        for run in 0..runs {
            let estimates = [
                DirectLighting::new(LightingStrategy::CosineHemisphere, radiance)
                    .estimate(&mut Pcg32::from_seed_and_index(1, run), directions),
                DirectLighting::light_sampling(&light, radiance)
                    .estimate(&mut Pcg32::from_seed_and_index(2, run), directions),
                DirectLighting::light_and_cosine(&light, MisHeuristic::Power, radiance)
                    .estimate(&mut Pcg32::from_seed_and_index(3, run), directions / 2),
                DirectLighting::light_and_cosine(&light, MisHeuristic::Balance, radiance)
                    .estimate(&mut Pcg32::from_seed_and_index(4, run), directions / 2),
                OneSampleMis::new(&mixture, MisHeuristic::Balance, radiance)
                    .expect("the probabilities sum to 1")
                    .estimate(&mut Pcg32::from_seed_and_index(5, run), directions),
            ];
            for (s, estimate) in squared.iter_mut().zip(estimates) {
                *s += (estimate.value - exact).powi(2);
            }
        }
        let cells: Vec<String> = squared
            .iter()
            .map(|s| {
                let rmse = (s / runs as f64).sqrt();
                format!("{rmse:.4e} ({:.2e})", rmse / exact)
            })
            .collect();
        println!(
            "{directions:>10}  {:>22}  {:>22}  {:>22}  {:>22}  {:>22}",
            cells[0], cells[1], cells[2], cells[3], cells[4]
        );
    }
}
