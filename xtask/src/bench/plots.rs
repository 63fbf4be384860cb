//! SVG plots of RMSE against N and RMSE against time, one line per configuration.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::report::ProblemReport;

fn err(e: &dyn std::fmt::Display) -> String {
    e.to_string()
}

/// One log–log chart; `x` picks the abscissa of a level.
fn chart(
    problem: &ProblemReport,
    path: &Path,
    x_label: &str,
    x: impl Fn(&super::study::Level) -> f64,
) -> Result<(), String> {
    let lines: Vec<(String, Vec<(f64, f64)>)> = problem
        .series
        .iter()
        .map(|s| {
            let points = s
                .levels
                .iter()
                .filter(|l| l.relative_rmse > 0.0 && x(l) > 0.0)
                .map(|l| (x(l), l.relative_rmse))
                .collect();
            (s.config.name.to_string(), points)
        })
        .collect();
    let all: Vec<(f64, f64)> = lines.iter().flat_map(|l| l.1.iter().copied()).collect();
    if all.is_empty() {
        return Err(format!(
            "{}: nothing to plot (every estimator exact)",
            problem.name
        ));
    }
    let (mut x_min, mut x_max, mut y_min, mut y_max) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(a, b) in &all {
        x_min = x_min.min(a);
        x_max = x_max.max(a);
        y_min = y_min.min(b);
        y_max = y_max.max(b);
    }
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&problem.name, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (x_min / 1.5..x_max * 1.5).log_scale(),
            (y_min / 2.0..y_max * 2.0).log_scale(),
        )
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("relative RMSE")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, (name, points)) in lines.into_iter().enumerate() {
        let color = Palette99::pick(i).to_rgba();
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        chart
            .draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 3, color.filled())),
            )
            .map_err(|e| err(&e))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Writes `<dir>/<slug>_rmse_vs_n.svg` and `<dir>/<slug>_rmse_vs_time.svg`.
pub fn write(problem: &ProblemReport, dir: &Path) -> Result<Vec<PathBuf>, String> {
    let by_n = dir.join(format!("{}_rmse_vs_n.svg", problem.slug));
    let by_time = dir.join(format!("{}_rmse_vs_time.svg", problem.slug));
    chart(problem, &by_n, "N (samples per estimate)", |l| l.n as f64)?;
    chart(problem, &by_time, "wall time per estimate (s)", |l| {
        l.seconds
    })?;
    Ok(vec![by_n, by_time])
}
