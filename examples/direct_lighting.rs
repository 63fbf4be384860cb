//! The seed notes' direct-lighting lesson, E(p) = ∫_H L(p, ω) cos θ dω, rendered.
//!
//! A diffuse plane under a spherical light (radius 0.4, centre 1 above the origin, radiance 5).
//! Four panels at the same samples per pixel, left to right:
//! 1. uniform hemisphere sampling, the notes' 2π/N Σ L cos θ;
//! 2. cosine-weighted hemisphere sampling;
//! 3. light (cone) sampling toward the sphere;
//! 4. multiple importance sampling of light and cosine, power heuristic.
//!
//! The exact irradiance is known, E = π L sin²α cos θ_c with sin α = r/d, so every panel's RMSE
//! is printed against it. Writes `docs/direct_lighting.png`.
//!
//! Run: `cargo run --release --example direct_lighting` (`-- --quick` renders a smaller image).

#[path = "common/svg.rs"]
mod svg;

use glam::DVec3;
use montecarlo::Pcg32;
use montecarlo::estimate::{
    DirectLighting, Estimator, LightingStrategy, MisHeuristic, SphereLight,
};

const LIGHT_CENTRE: DVec3 = DVec3::new(0.0, 0.0, 1.0);
const LIGHT_RADIUS: f64 = 0.4;
const LIGHT_RADIANCE: f64 = 5.0;
const EXTENT: f64 = 2.0;

/// Radiance arriving at `point` from direction `w`: the light's if the ray hits the sphere.
fn radiance(point: DVec3, w: DVec3) -> f64 {
    let to_centre = LIGHT_CENTRE - point;
    let along = w.dot(to_centre);
    let miss_squared = to_centre.length_squared() - along * along;
    if along > 0.0 && miss_squared <= LIGHT_RADIUS * LIGHT_RADIUS {
        LIGHT_RADIANCE
    } else {
        0.0
    }
}

fn exact_irradiance(point: DVec3) -> f64 {
    let to_centre = LIGHT_CENTRE - point;
    let distance = to_centre.length();
    let sin_squared = (LIGHT_RADIUS / distance).powi(2);
    core::f64::consts::PI * LIGHT_RADIANCE * sin_squared * (to_centre.z / distance)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let out = svg::output_path("direct_lighting.png");
    let size: u32 = if quick { 48 } else { 192 };
    let samples_per_pixel = 16u64;
    let names = [
        "uniform hemisphere",
        "cosine hemisphere",
        "light cone",
        "MIS (power)",
    ];

    let mut panels = vec![vec![0.0f64; (size * size) as usize]; 4];
    let mut squared_error = [0.0f64; 4];
    let mut peak = 0.0f64;
    for y in 0..size {
        for x in 0..size {
            let point = DVec3::new(
                EXTENT * (2.0 * (x as f64 + 0.5) / size as f64 - 1.0),
                EXTENT * (2.0 * (y as f64 + 0.5) / size as f64 - 1.0),
                0.0,
            );
            let to_centre = LIGHT_CENTRE - point;
            let light = SphereLight::new(
                to_centre.normalize(),
                (LIGHT_RADIUS / to_centre.length()).powi(2),
            )
            .expect("the light is in front of every point");
            let strategies = [
                LightingStrategy::UniformHemisphere,
                LightingStrategy::CosineHemisphere,
                LightingStrategy::LightCone(light),
                LightingStrategy::MultipleImportance(light, MisHeuristic::Power),
            ];
            let exact = exact_irradiance(point);
            peak = peak.max(exact);
            let pixel = (y * size + x) as u64;
            for (panel, strategy) in strategies.into_iter().enumerate() {
                let mut rng = Pcg32::from_seed_and_index(panel as u64, pixel);
                let estimate = DirectLighting::new(strategy, |w: DVec3| radiance(point, w))
                    .estimate(&mut rng, samples_per_pixel);
                panels[panel][pixel as usize] = estimate.value;
                squared_error[panel] += (estimate.value - exact).powi(2);
            }
        }
    }
    println!(
        "{size}×{size} pixels, {samples_per_pixel} samples per pixel, exact reference E = πL sin²α cos θ_c"
    );
    for (name, error) in names.iter().zip(squared_error) {
        println!(
            "  {name:<20} RMSE {:.4e}",
            (error / (size * size) as f64).sqrt()
        );
    }
    write_png(&out, &panels, size, peak).expect("writing the PNG");
    println!("wrote {out}");
}

/// The panels side by side with 4-pixel gaps, exposure so the brightest exact value maps to
/// 0.9, then the sRGB curve.
fn write_png(
    path: &str,
    panels: &[Vec<f64>],
    size: u32,
    peak: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let gap = 4;
    let width = 4 * size + 3 * gap;
    let mut pixels = vec![255u8; (width * size) as usize];
    for (panel, values) in panels.iter().enumerate() {
        for y in 0..size {
            for x in 0..size {
                let linear = (0.9 * values[(y * size + x) as usize] / peak).clamp(0.0, 1.0);
                let srgb = if linear <= 0.003_130_8 {
                    12.92 * linear
                } else {
                    1.055 * linear.powf(1.0 / 2.4) - 0.055
                };
                let column = panel as u32 * (size + gap) + x;
                pixels[(y * width + column) as usize] = (255.0 * srgb).round() as u8;
            }
        }
    }
    if let Some(parent) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(parent)?;
    }
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, width, size);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    encoder.write_header()?.write_image_data(&pixels)?;
    Ok(())
}
