//! The SVG of a failed row: observed and expected counts per cell, and their signed difference.

use crate::report::slug;
use crate::suite::Row;
use plotters::prelude::*;

/// Writes `<dir>/<slug>.svg`.
pub fn write_svg(row: &Row, dir: &std::path::Path) -> Result<std::path::PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{}.svg", slug(row)));
    let h = &row.histogram;
    let cells = h.observed.len().max(1);
    let top = h
        .observed
        .iter()
        .chain(&h.expected)
        .fold(1.0f64, |a, &b| a.max(b))
        * 1.05;
    let diff: Vec<f64> = h
        .observed
        .iter()
        .zip(&h.expected)
        .map(|(o, e)| o - e)
        .collect();
    let span = diff.iter().fold(1.0f64, |a, &b| a.max(b.abs())) * 1.05;
    let title = format!(
        "{} {} {} — {}",
        row.sampler, row.params, row.precision, row.test
    );
    let err = |e: &dyn std::fmt::Display| e.to_string();
    {
        let root = SVGBackend::new(&path, (1000, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let (upper, lower) = root.split_vertically(440);
        let mut chart = ChartBuilder::on(&upper)
            .caption(&title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..cells as f64, 0f64..top)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .x_desc("cell")
            .y_desc("count")
            .draw()
            .map_err(|e| err(&e))?;
        let step = |v: &[f64]| -> Vec<(f64, f64)> {
            v.iter()
                .enumerate()
                .flat_map(|(i, &c)| [(i as f64, c), (i as f64 + 1.0, c)])
                .collect()
        };
        chart
            .draw_series(LineSeries::new(step(&h.expected), &BLUE))
            .map_err(|e| err(&e))?
            .label("expected")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(LineSeries::new(step(&h.observed), &RED))
            .map_err(|e| err(&e))?
            .label("observed")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
        chart
            .configure_series_labels()
            .background_style(WHITE)
            .border_style(BLACK)
            .draw()
            .map_err(|e| err(&e))?;
        let mut lower_chart = ChartBuilder::on(&lower)
            .caption("observed − expected", ("sans-serif", 16))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..cells as f64, -span..span)
            .map_err(|e| err(&e))?;
        lower_chart
            .configure_mesh()
            .x_desc("cell")
            .y_desc("difference")
            .draw()
            .map_err(|e| err(&e))?;
        lower_chart
            .draw_series(LineSeries::new(
                vec![(0.0, 0.0), (cells as f64, 0.0)],
                &BLACK,
            ))
            .map_err(|e| err(&e))?;
        lower_chart
            .draw_series(LineSeries::new(step(&diff), &MAGENTA))
            .map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    Ok(path)
}
