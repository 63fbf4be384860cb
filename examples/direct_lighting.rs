//! The seed notes' direct-lighting lesson, E(p) = ∫_H L(p, ω) cos θ dω, rendered.
//!
//! A diffuse plane under three lights in turn, one row of the picture each: a spherical light
//! (radius 0.4, centre 1 above the origin, radiance 5), a square light (side 1, 1 above the
//! origin, facing down) and a triangle light at the same height. Four panels per row at the
//! same samples per pixel, left to right:
//! 1. uniform hemisphere sampling, the notes' 2π/N Σ L cos θ;
//! 2. cosine-weighted hemisphere sampling;
//! 3. light sampling: the sphere's cone, the polygons' solid angle (spherical rectangle and
//!    triangle sampling);
//! 4. multiple importance sampling of light and cosine, power heuristic.
//!
//! The exact irradiance is known, E = π L sin²α cos θ_c with sin α = r/d for the sphere and
//! Lambert's E = L/2 · |Σᵢ θᵢ (n·γᵢ)| for the polygons, so every panel's RMSE is printed
//! against it. Writes `docs/direct_lighting.png`.
//!
//! Run: `cargo run --release --example direct_lighting` (`-- --quick` renders a smaller image).

#[path = "common/svg.rs"]
mod svg;

use glam::DVec3;
use montecarlo::Pcg32;
use montecarlo::estimate::{
    DirectLighting, Estimator, Light, LightingStrategy, MisHeuristic, PolygonSampling,
    RectangleLight, SphereLight, TriangleLight,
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

/// Lambert's irradiance from a polygon of radiance `radiance` with vertices `vertices` relative
/// to the point (all above its horizon), normal +z: E = L/2 · |Σᵢ θᵢ (n·γᵢ)|, θᵢ the angle
/// between vᵢ and vᵢ₊₁ and γᵢ the unit normal of vᵢ × vᵢ₊₁.
fn lambert(vertices: &[DVec3], radiance: f64) -> f64 {
    let mut sum = 0.0;
    for (i, &a) in vertices.iter().enumerate() {
        let b = vertices[(i + 1) % vertices.len()];
        let cross = a.cross(b);
        let angle = cross.length().atan2(a.dot(b));
        sum += angle * cross.z / cross.length();
    }
    0.5 * radiance * sum.abs()
}

const POLYGON_RADIANCE: f64 = 2.0;

/// The square light's corners and the triangle light's vertices, in world space.
const SQUARE: [DVec3; 4] = [
    DVec3::new(-0.5, -0.5, 1.0),
    DVec3::new(0.5, -0.5, 1.0),
    DVec3::new(0.5, 0.5, 1.0),
    DVec3::new(-0.5, 0.5, 1.0),
];
const TRIANGLE: [DVec3; 3] = [
    DVec3::new(-0.6, -0.5, 1.0),
    DVec3::new(0.7, -0.3, 1.0),
    DVec3::new(-0.1, 0.6, 1.0),
];

/// One pixel of one row: the four estimates and the exact irradiance at `point`.
fn pixel_estimates(row: usize, point: DVec3, pixel: u64, samples: u64) -> ([f64; 4], f64) {
    let mut values = [0.0; 4];
    let seed = |panel: usize| Pcg32::from_seed_and_index((4 * row + panel) as u64, pixel);
    match row {
        0 => {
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
            for (panel, strategy) in strategies.into_iter().enumerate() {
                values[panel] = DirectLighting::new(strategy, |w: DVec3| radiance(point, w))
                    .estimate(&mut seed(panel), samples)
                    .value;
            }
            (values, exact_irradiance(point))
        }
        _ => {
            let relative: Vec<DVec3> = if row == 1 { &SQUARE[..] } else { &TRIANGLE[..] }
                .iter()
                .map(|&v| v - point)
                .collect();
            let light: Box<dyn Light<f64>> = if row == 1 {
                Box::new(
                    RectangleLight::new(
                        relative[0],
                        relative[1] - relative[0],
                        relative[3] - relative[0],
                        POLYGON_RADIANCE,
                        PolygonSampling::SolidAngle,
                    )
                    .expect("the square is above every point"),
                )
            } else {
                Box::new(
                    TriangleLight::new(
                        relative[0],
                        relative[1],
                        relative[2],
                        POLYGON_RADIANCE,
                        PolygonSampling::SolidAngle,
                    )
                    .expect("the triangle is above every point"),
                )
            };
            let light = light.as_ref();
            let seen = |w: DVec3| light.radiance(w);
            values[0] = DirectLighting::new(LightingStrategy::UniformHemisphere, seen)
                .estimate(&mut seed(0), samples)
                .value;
            values[1] = DirectLighting::new(LightingStrategy::CosineHemisphere, seen)
                .estimate(&mut seed(1), samples)
                .value;
            values[2] = DirectLighting::light_sampling(light, seen)
                .estimate(&mut seed(2), samples)
                .value;
            values[3] = DirectLighting::light_and_cosine(light, MisHeuristic::Power, seen)
                .estimate(&mut seed(3), samples)
                .value;
            (values, lambert(&relative, POLYGON_RADIANCE))
        }
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let out = svg::output_path("direct_lighting.png");
    let size: u32 = if quick { 48 } else { 192 };
    let samples_per_pixel = 16u64;
    let names = [
        "uniform hemisphere",
        "cosine hemisphere",
        "light sampling",
        "MIS (power)",
    ];

    let rows = ["sphere light", "square light", "triangle light"];
    let mut panels = vec![vec![vec![0.0f64; (size * size) as usize]; 4]; rows.len()];
    let mut squared_error = vec![[0.0f64; 4]; rows.len()];
    let mut peak = vec![0.0f64; rows.len()];
    for (row, panels) in panels.iter_mut().enumerate() {
        for y in 0..size {
            for x in 0..size {
                let point = DVec3::new(
                    EXTENT * (2.0 * (x as f64 + 0.5) / size as f64 - 1.0),
                    EXTENT * (2.0 * (y as f64 + 0.5) / size as f64 - 1.0),
                    0.0,
                );
                let pixel = (y * size + x) as u64;
                let (values, exact) = pixel_estimates(row, point, pixel, samples_per_pixel);
                peak[row] = peak[row].max(exact);
                for (panel, value) in values.into_iter().enumerate() {
                    panels[panel][pixel as usize] = value;
                    squared_error[row][panel] += (value - exact).powi(2);
                }
            }
        }
    }
    println!(
        "{size}×{size} pixels, {samples_per_pixel} samples per pixel; exact references: E = πL sin²α cos θ_c (sphere), Lambert's formula (polygons)"
    );
    for (row, name) in rows.iter().enumerate() {
        println!("{name}:");
        for (strategy, error) in names.iter().zip(squared_error[row]) {
            println!(
                "  {strategy:<20} RMSE {:.4e}",
                (error / (size * size) as f64).sqrt()
            );
        }
    }
    write_png(&out, &panels, size, &peak).expect("writing the PNG");
    println!("wrote {out}");
}

/// Each row's panels side by side with 4-pixel gaps, the rows stacked with the same gaps; each
/// row exposed so that its brightest exact value maps to 0.9, then the sRGB curve.
fn write_png(
    path: &str,
    rows: &[Vec<Vec<f64>>],
    size: u32,
    peak: &[f64],
) -> Result<(), Box<dyn std::error::Error>> {
    let gap = 4;
    let width = 4 * size + 3 * gap;
    let height = rows.len() as u32 * size + (rows.len() as u32 - 1) * gap;
    let mut pixels = vec![255u8; (width * height) as usize];
    for (row, (panels, &peak)) in rows.iter().zip(peak).enumerate() {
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
                    let line = row as u32 * (size + gap) + y;
                    pixels[(line * width + column) as usize] = (255.0 * srgb).round() as u8;
                }
            }
        }
    }
    if let Some(parent) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(parent)?;
    }
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut encoder = png::Encoder::new(file, width, height);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    encoder.write_header()?.write_image_data(&pixels)?;
    Ok(())
}
