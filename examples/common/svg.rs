//! A few lines of SVG for the examples' plots: axes, polylines, bars, points, a legend.
#![allow(dead_code)] // Each example uses a different part of this module.

use std::fmt::Write;

/// A plot in data coordinates mapped onto a `width × height` pixel canvas with margins.
pub struct Plot {
    pub width: f64,
    pub height: f64,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    body: String,
}

const MARGIN: f64 = 50.0;

impl Plot {
    pub fn new(width: f64, height: f64, x_range: (f64, f64), y_range: (f64, f64)) -> Self {
        Self {
            width,
            height,
            x_range,
            y_range,
            body: String::new(),
        }
    }

    pub fn x(&self, x: f64) -> f64 {
        MARGIN
            + (x - self.x_range.0) / (self.x_range.1 - self.x_range.0) * (self.width - 2.0 * MARGIN)
    }

    pub fn y(&self, y: f64) -> f64 {
        self.height
            - MARGIN
            - (y - self.y_range.0) / (self.y_range.1 - self.y_range.0)
                * (self.height - 2.0 * MARGIN)
    }

    pub fn axes(&mut self, x_label: &str, y_label: &str, ticks: usize) {
        let (x0, x1, y0, y1) = (
            self.x(self.x_range.0),
            self.x(self.x_range.1),
            self.y(self.y_range.0),
            self.y(self.y_range.1),
        );
        let _ = write!(
            self.body,
            r#"<path d="M{x0:.1},{y1:.1} V{y0:.1} H{x1:.1}" fill="none" stroke="black"/>"#
        );
        for i in 0..=ticks {
            let t = i as f64 / ticks as f64;
            let xv = self.x_range.0 + t * (self.x_range.1 - self.x_range.0);
            let yv = self.y_range.0 + t * (self.y_range.1 - self.y_range.0);
            let (px, py) = (self.x(xv), self.y(yv));
            let _ = write!(
                self.body,
                r#"<text x="{px:.1}" y="{:.1}" font-size="11" text-anchor="middle">{xv:.3}</text><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{yv:.3}</text>"#,
                y0 + 15.0,
                x0 - 5.0,
                py + 4.0
            );
        }
        let _ = write!(
            self.body,
            r#"<text x="{:.1}" y="{:.1}" font-size="13" text-anchor="middle">{x_label}</text><text x="14" y="{:.1}" font-size="13" text-anchor="middle" transform="rotate(-90 14 {:.1})">{y_label}</text>"#,
            0.5 * (x0 + x1),
            self.height - 10.0,
            0.5 * (y0 + y1),
            0.5 * (y0 + y1)
        );
    }

    pub fn polyline(&mut self, points: &[(f64, f64)], colour: &str, dashed: bool) {
        let mut d = String::new();
        for (i, &(x, y)) in points.iter().enumerate() {
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if i == 0 { "M" } else { "L" },
                self.x(x),
                self.y(y)
            );
        }
        let dash = if dashed {
            r#" stroke-dasharray="5,4""#
        } else {
            ""
        };
        let _ = write!(
            self.body,
            r#"<path d="{d}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>"#
        );
    }

    pub fn bar(&mut self, x0: f64, x1: f64, height: f64, colour: &str) {
        let (left, right, top, bottom) = (
            self.x(x0),
            self.x(x1),
            self.y(height),
            self.y(self.y_range.0),
        );
        let _ = write!(
            self.body,
            r#"<rect x="{left:.2}" y="{top:.2}" width="{:.2}" height="{:.2}" fill="{colour}"/>"#,
            right - left,
            bottom - top
        );
    }

    pub fn legend(&mut self, row: usize, text: &str, colour: &str) {
        let (x, y) = (MARGIN + 15.0, MARGIN + 5.0 + 16.0 * row as f64);
        let _ = write!(
            self.body,
            r#"<rect x="{x:.1}" y="{:.1}" width="14" height="4" fill="{colour}"/><text x="{:.1}" y="{:.1}" font-size="12">{text}</text>"#,
            y - 4.0,
            x + 20.0,
            y + 1.0
        );
    }

    pub fn title(&mut self, text: &str) {
        let _ = write!(
            self.body,
            r#"<text x="{:.1}" y="20" font-size="14" text-anchor="middle">{text}</text>"#,
            0.5 * self.width
        );
    }

    pub fn finish(self) -> String {
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" font-family="sans-serif"><rect width="100%" height="100%" fill="white"/>{}</svg>"#,
            self.width, self.height, self.body
        )
    }
}

/// Writes `contents` to `path`, creating the folder.
pub fn write_file(path: &str, contents: &str) -> std::io::Result<()> {
    if let Some(parent) = std::path::Path::new(path).parent() {
        std::fs::create_dir_all(parent)?;
    }
    std::fs::write(path, contents)
}

/// Where the examples write their pictures: `docs/` by default, or the folder named by the
/// `MONTECARLO_DOCS_DIR` environment variable (CI points it into `target/`).
pub fn output_path(file_name: &str) -> String {
    let folder = std::env::var("MONTECARLO_DOCS_DIR").unwrap_or_else(|_| "docs".to_string());
    format!("{folder}/{file_name}")
}
