//! The seed notes' inversion method: normalize the pdf, integrate it to a CDF, push a uniform
//! U ∈ [0, 1) through the inverse CDF.
//!
//! 1. The exponential, p(x) = λe^(−λx), F(x) = 1 − e^(−λx), x = −ln(1 − U)/λ, computed as
//!    −ln_1p(−U)/λ so small U keeps every digit. Writes an SVG histogram of 10⁵ samples against
//!    the pdf: `docs/inversion_exponential.svg`.
//! 2. The same method on a table: `PiecewiseConstant2D` over an image-like 64 × 32 environment
//!    map (a sky gradient with a sun), marginal CDF over rows then a conditional CDF per row.
//!    Writes a scatter plot of 3000 samples over the map: `docs/inversion_table_2d.png`.
//!
//! Run: `cargo run --release --example inversion` (`-- --quick` for fewer samples).

#[path = "common/svg.rs"]
mod svg;

use montecarlo::Pcg32;
use montecarlo::inversion::{Exponential, PiecewiseConstant2D};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    let mut rng = Pcg32::new(42, 54);

    // 1. The exponential by inversion.
    let rate = 1.5f64;
    let exponential = Exponential::new(rate)?;
    let samples = if quick { 10_000 } else { 100_000 };
    let (bins, upper) = (40usize, 4.0f64);
    let mut counts = vec![0u64; bins];
    let mut sum = 0.0;
    for _ in 0..samples {
        let x = exponential.sample(rng.uniform::<f64>());
        sum += x;
        if x < upper {
            counts[(x / upper * bins as f64) as usize] += 1;
        }
    }
    println!(
        "exponential λ = {rate}: sample mean {:.4} (exact 1/λ = {:.4})",
        sum / samples as f64,
        1.0 / rate
    );
    let bin_width = upper / bins as f64;
    let mut plot = svg::Plot::new(640.0, 400.0, (0.0, upper), (0.0, rate * 1.05));
    plot.title("Exponential by inversion: histogram of x = −ln(1 − U)/λ against λe^(−λx)");
    for (i, &count) in counts.iter().enumerate() {
        let density = count as f64 / (samples as f64 * bin_width);
        plot.bar(
            i as f64 * bin_width,
            (i as f64 + 0.95) * bin_width,
            density,
            "#9ecae1",
        );
    }
    let curve: Vec<(f64, f64)> = (0..=200)
        .map(|i| i as f64 * upper / 200.0)
        .map(|x| (x, exponential.pdf(x)))
        .collect();
    plot.polyline(&curve, "#d62728", false);
    plot.axes("x", "density", 4);
    plot.legend(0, &format!("histogram of {samples} samples"), "#9ecae1");
    plot.legend(1, "pdf λe^(−λx), λ = 1.5", "#d62728");
    let exponential_path = svg::output_path("inversion_exponential.svg");
    svg::write_file(&exponential_path, &plot.finish())?;
    println!("wrote {exponential_path}");

    // 2. A 2D table: an environment map with a sky gradient and a sun.
    let (width, height) = (64usize, 32usize);
    let mut map = vec![0.0f64; width * height];
    for row in 0..height {
        for column in 0..width {
            let (x, y) = (
                (column as f64 + 0.5) / width as f64,
                (row as f64 + 0.5) / height as f64,
            );
            let sky = 0.2 + 0.8 * y;
            let sun = 40.0 * (-((x - 0.3).powi(2) + (y - 0.75).powi(2)) / 0.002).exp();
            map[row * width + column] = sky + sun;
        }
    }
    let table = PiecewiseConstant2D::new(&map, width, height, [0.0, 0.0], [1.0, 1.0])?;
    let peak = map.iter().cloned().fold(0.0, f64::max);
    // The scatter plot as a PNG: the table in grey (brighter = more mass), samples in red.
    let scale = 8usize;
    let (image_width, image_height) = (width * scale, height * scale);
    let mut rgb = vec![0u8; 3 * image_width * image_height];
    for py in 0..image_height {
        for px in 0..image_width {
            let (row, column) = (height - 1 - py / scale, px / scale);
            let grey = (40.0 + 200.0 * (map[row * width + column] / peak).powf(0.3)) as u8;
            rgb[3 * (py * image_width + px)..][..3].copy_from_slice(&[grey, grey, grey]);
        }
    }
    let points = if quick { 500 } else { 3000 };
    let mut near_sun = 0;
    for _ in 0..points {
        let p = table.sample(rng.uniform_2d());
        if (p.x - 0.3).powi(2) + (p.y - 0.75).powi(2) < 0.01 {
            near_sun += 1;
        }
        let (px, py) = (
            (p.x * image_width as f64) as usize,
            ((1.0 - p.y) * image_height as f64) as usize,
        );
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let (x, y) = (
                (px + dx).min(image_width - 1),
                (py + dy).min(image_height - 1),
            );
            rgb[3 * (y * image_width + x)..][..3].copy_from_slice(&[220, 30, 30]);
        }
    }
    let table_path = svg::output_path("inversion_table_2d.png");
    let file = std::io::BufWriter::new(std::fs::File::create(&table_path)?);
    let mut encoder = png::Encoder::new(file, image_width as u32, image_height as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::High);
    encoder.write_header()?.write_image_data(&rgb)?;
    println!("2D table: {near_sun} of {points} samples within 0.1 of the sun; wrote {table_path}");
    Ok(())
}
