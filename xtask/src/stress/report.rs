//! The table of worst cases that `cargo xtask stress` prints.

use std::fmt::Write as _;

/// One line of the table: one check on one subject.
#[derive(Clone, Debug)]
pub struct Row {
    /// The part of the suite: `1D sweep`, `2D warp`, `extreme`, `estimator`.
    pub group: &'static str,
    /// What was checked: a sampler with its parameters.
    pub subject: String,
    /// Which property.
    pub check: &'static str,
    /// The worst value seen, formatted.
    pub worst: String,
    /// The input that produced it.
    pub at: String,
    /// The bound it is held to (`—` for a measurement with no bound).
    pub limit: String,
    /// How many inputs were checked.
    pub tested: u64,
    /// How many broke the bound.
    pub violations: u64,
}

/// Every row gathered so far.
#[derive(Default)]
pub struct Report {
    rows: Vec<Row>,
}

impl Report {
    /// Appends a row.
    pub fn push(&mut self, row: Row) {
        self.rows.push(row);
    }

    /// A row from its parts.
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        group: &'static str,
        subject: impl Into<String>,
        check: &'static str,
        worst: impl Into<String>,
        at: impl Into<String>,
        limit: impl Into<String>,
        tested: u64,
        violations: u64,
    ) {
        self.push(Row {
            group,
            subject: subject.into(),
            check,
            worst: worst.into(),
            at: at.into(),
            limit: limit.into(),
            tested,
            violations,
        });
    }

    /// The number of rows with a violation.
    pub fn failed_rows(&self) -> usize {
        self.rows.iter().filter(|r| r.violations > 0).count()
    }

    /// The rows.
    pub fn rows(&self) -> &[Row] {
        &self.rows
    }

    /// The table, in Markdown.
    pub fn markdown(&self) -> String {
        let mut out = String::new();
        out.push_str("| group | subject | check | worst | at | limit | tested | violations |\n");
        out.push_str("|---|---|---|---|---|---|---:|---:|\n");
        for r in &self.rows {
            let flag = if r.violations > 0 { " **FAIL**" } else { "" };
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {} | {} | {}{} |",
                r.group,
                r.subject.replace('|', "\\|"),
                r.check,
                r.worst.replace('|', "\\|"),
                r.at.replace('|', "\\|"),
                r.limit,
                r.tested,
                r.violations,
                flag
            );
        }
        out
    }
}

/// The worst value of a measurement and where it happened.
#[derive(Clone, Copy, Debug)]
pub struct Worst<T> {
    /// The worst value (larger is worse); NaN counts as worse than anything.
    pub value: f64,
    /// The input.
    pub at: Option<T>,
    /// How many inputs exceeded the limit.
    pub violations: u64,
    /// How many inputs were measured.
    pub count: u64,
}

impl<T: Copy> Default for Worst<T> {
    fn default() -> Self {
        Self {
            value: 0.0,
            at: None,
            violations: 0,
            count: 0,
        }
    }
}

impl<T: Copy> Worst<T> {
    /// Records `value` at `at`; it violates when it is not `<= limit` (so NaN violates).
    #[inline]
    pub fn record(&mut self, value: f64, limit: f64, at: T) {
        self.count += 1;
        if !(value <= limit) {
            self.violations += 1;
        }
        let worse = match self.at {
            None => true,
            Some(_) => !self.value.is_nan() && (value.is_nan() || value > self.value),
        };
        if worse {
            self.value = value;
            self.at = Some(at);
        }
    }

    /// Records a pass/fail observation (worst = 1 on failure, 0 otherwise).
    #[inline]
    pub fn flag(&mut self, failed: bool, at: T) {
        self.record(if failed { 1.0 } else { 0.0 }, 0.5, at);
    }

    /// Combines two partial results (of different inputs).
    pub fn merge(&mut self, other: &Worst<T>) {
        self.count += other.count;
        self.violations += other.violations;
        if other.at.is_some()
            && (self.at.is_none()
                || other.value.is_nan()
                || (!self.value.is_nan() && other.value > self.value))
        {
            self.value = other.value;
            self.at = other.at;
        }
    }
}

/// An f32's shortest round-trip form and its bits.
pub fn f32_input(u: f32) -> String {
    format!("u = {u:e} (0x{:08x})", u.to_bits())
}

/// A pair of f32 uniforms.
pub fn f32_pair(u: [f32; 2]) -> String {
    format!("u = ({:e}, {:e})", u[0], u[1])
}
