//! The table of rows, and the artefacts of a failed row.

use crate::suite::Row;

fn fmt_p(p: f64) -> String {
    if p == 0.0 {
        "0".into()
    } else if p < 1e-3 {
        format!("{p:.2e}")
    } else {
        format!("{p:.4}")
    }
}

/// The table, as printed on stdout.
pub fn table(rows: &[Row]) -> String {
    let header = [
        "sampler",
        "parameters",
        "precision",
        "test",
        "N",
        "statistic",
        "p-value",
        "verdict",
    ];
    let cells: Vec<[String; 8]> = rows
        .iter()
        .map(|r| {
            [
                r.sampler.clone(),
                r.params.clone(),
                r.precision.to_string(),
                r.test.clone(),
                r.n.to_string(),
                format!("{:.5}", r.statistic),
                fmt_p(r.p_value),
                r.verdict.clone(),
            ]
        })
        .collect();
    let mut widths = header.map(|h| h.chars().count());
    for c in &cells {
        for (w, s) in widths.iter_mut().zip(c) {
            *w = (*w).max(s.chars().count());
        }
    }
    let line = |c: &[String]| {
        let mut s = String::from("|");
        for (w, v) in widths.iter().zip(c) {
            s.push(' ');
            s.push_str(v);
            s.push_str(&" ".repeat(w - v.chars().count() + 1));
            s.push('|');
        }
        s.push('\n');
        s
    };
    let mut out = line(&header.map(String::from));
    out.push('|');
    for w in widths {
        out.push_str(&"-".repeat(w + 2));
        out.push('|');
    }
    out.push('\n');
    for c in &cells {
        out.push_str(&line(c));
    }
    out
}

/// A file-name-safe name for a row.
pub fn slug(row: &Row) -> String {
    let raw = format!(
        "{}_{}_{}_{}",
        row.sampler, row.params, row.precision, row.test
    );
    let mut s: String = raw
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .collect();
    while s.contains("__") {
        s = s.replace("__", "_");
    }
    s.trim_matches('_').to_string()
}

/// Writes `<dir>/<slug>.csv` (cell, observed, expected, signed difference) for a failed row.
pub fn write_csv(row: &Row, dir: &std::path::Path) -> std::io::Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir)?;
    let path = dir.join(format!("{}.csv", slug(row)));
    let mut s = String::from("cell,observed,expected,difference\n");
    for (i, (o, e)) in row
        .histogram
        .observed
        .iter()
        .zip(&row.histogram.expected)
        .enumerate()
    {
        s.push_str(&format!("{i},{o},{e},{}\n", o - e));
    }
    std::fs::write(&path, s)?;
    Ok(path)
}
